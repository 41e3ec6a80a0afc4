// KITTI / SemanticKITTI per-scan files: velodyne `.bin` (4 float32 per point: x, y, z [m] in the
// sensor frame, reflectance in [0, 1]) and `.label` (one uint32 per point: lower 16 bits the
// SemanticKITTI class id, upper 16 bits the instance id).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "orfield/core/expected.hpp"
#include "orfield/core/point_cloud.hpp"
#include "orfield/export.hpp"

namespace orfield::io {

struct ScanReadStats {
  std::size_t points_in_file = 0;
  std::size_t dropped_nonfinite = 0;  // points with a NaN or inf coordinate, removed
};

// The most points a scan file may hold: 10 M (160 MB of `.bin`), about 80 times a 64-beam
// scan. A larger file is an error naming it before anything is allocated.
inline constexpr std::size_t kMaxScanPoints = 10'000'000;

// Reads a `.bin`; its size must be a multiple of 16 bytes and at most kMaxScanPoints points.
// Non-finite points are dropped and counted in *stats (optional). Errors name the file and the
// offending size.
ORFIELD_API core::Expected<core::PointCloud> readVelodyneBin(const std::filesystem::path& file,
                                                             ScanReadStats* stats = nullptr);
// The same on bytes already in memory; `origin` names them in errors.
ORFIELD_API core::Expected<core::PointCloud> parseVelodyneBin(std::string_view bytes,
                                                              const std::string& origin,
                                                              ScanReadStats* stats = nullptr);

// Reads a `.label` into cloud->labels; the label count must equal cloud->size().
ORFIELD_API core::Status readLabels(const std::filesystem::path& file, core::PointCloud* cloud);

// A scan and its labels: the label count must equal the point count in the `.bin`; non-finite
// points are dropped afterwards together with their labels.
ORFIELD_API core::Expected<core::PointCloud> readScanWithLabels(const std::filesystem::path& bin,
                                                                const std::filesystem::path& label,
                                                                ScanReadStats* stats = nullptr);

// Bytes of a `.bin` / `.label` for `cloud` (labels: empty string when the cloud has none).
ORFIELD_API std::string encodeVelodyneBin(const core::PointCloud& cloud);
ORFIELD_API std::string encodeLabels(const core::PointCloud& cloud);

}  // namespace orfield::io
