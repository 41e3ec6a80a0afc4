// PointCloud: one LiDAR scan in the sensor frame (x forward, y left, z up, metres), laid out
// exactly as a KITTI .bin (4 float32 per point) so that reading a scan is a single copy.
// Optional per-point labels use SemanticKITTI ids (lower 16 bits: class, upper: instance).
#pragma once

#include <cstdint>
#include <vector>

#include "orfield/core/status.hpp"
#include "orfield/export.hpp"

namespace orfield::core {

struct PointXYZI {
  float x = 0.f;
  float y = 0.f;
  float z = 0.f;
  float intensity = 0.f;  // reflectance in [0, 1]
};
static_assert(sizeof(PointXYZI) == 16, "PointXYZI must match the KITTI .bin layout");

struct ORFIELD_API PointCloud {
  std::vector<PointXYZI> points;
  std::vector<std::uint32_t> labels;  // empty, or one per point

  std::size_t size() const { return points.size(); }
  bool empty() const { return points.empty(); }
  bool hasLabels() const { return !labels.empty(); }
  static std::uint16_t semanticClass(std::uint32_t label) { return label & 0xFFFFu; }

  // Labels, when present, number exactly one per point.
  Status validate() const;
};

}  // namespace orfield::core
