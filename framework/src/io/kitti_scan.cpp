#include "orfield/io/kitti_scan.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>

namespace orfield::io {
namespace {

// Removes non-finite points (and their labels) in place; returns how many went.
std::size_t dropNonFinite(core::PointCloud* cloud) {
  auto& pts = cloud->points;
  std::size_t out = 0;
  const bool labels = cloud->labels.size() == pts.size();
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const auto& p = pts[i];
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) &&
        std::isfinite(p.intensity)) {
      if (out != i) {
        pts[out] = p;
        if (labels) cloud->labels[out] = cloud->labels[i];
      }
      ++out;
    }
  }
  const std::size_t dropped = pts.size() - out;
  pts.resize(out);
  if (labels) cloud->labels.resize(out);
  return dropped;
}

bool allFinite(const std::vector<core::PointXYZI>& pts) {
  // A branch-free scan: NaN/inf have all exponent bits set.
  const auto* words = reinterpret_cast<const std::uint32_t*>(pts.data());
  std::uint32_t bad = 0;
  const std::size_t n = pts.size() * 4;
  for (std::size_t i = 0; i < n; ++i)
    bad |= static_cast<std::uint32_t>((words[i] & 0x7F800000u) == 0x7F800000u);
  return bad == 0;
}

core::Status badSize(const std::string& origin, std::size_t bytes) {
  return core::parseError("velodyne scan " + origin + " has " + std::to_string(bytes) +
                          " bytes, not a multiple of 16 (4 float32 per point): truncated or not a "
                          "KITTI .bin");
}

core::Status checkPointCount(const std::string& origin, std::size_t bytes) {
  if (bytes % sizeof(core::PointXYZI) != 0) return badSize(origin, bytes);
  if (bytes / sizeof(core::PointXYZI) > kMaxScanPoints) {
    return core::invalidArgument("velodyne scan " + origin + " has " +
                                 std::to_string(bytes / sizeof(core::PointXYZI)) +
                                 " points, more than the " + std::to_string(kMaxScanPoints) +
                                 " a scan may hold (io::kMaxScanPoints): not a LiDAR scan?");
  }
  return core::Status::ok();
}

}  // namespace

core::Expected<core::PointCloud> parseVelodyneBin(std::string_view bytes, const std::string& origin,
                                                  ScanReadStats* stats) {
  ORFIELD_RETURN_IF_ERROR(checkPointCount(origin, bytes.size()));
  core::PointCloud cloud;
  cloud.points.resize(bytes.size() / sizeof(core::PointXYZI));
  if (!bytes.empty()) std::memcpy(cloud.points.data(), bytes.data(), bytes.size());
  ScanReadStats local;
  local.points_in_file = cloud.points.size();
  if (!allFinite(cloud.points)) local.dropped_nonfinite = dropNonFinite(&cloud);
  if (stats) *stats = local;
  return cloud;
}

namespace {

core::Expected<core::PointCloud> readBinRaw(const std::filesystem::path& file) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(file, ec);
  if (ec) return core::notFound("velodyne scan " + file.string() + ": " + ec.message());
  ORFIELD_RETURN_IF_ERROR(checkPointCount(file.string(), size));
  std::FILE* f = std::fopen(file.c_str(), "rb");
  if (f == nullptr) return core::ioError("cannot open velodyne scan " + file.string());
  core::PointCloud cloud;
  cloud.points.resize(size / sizeof(core::PointXYZI));
  const std::size_t got = size == 0 ? 0 : std::fread(cloud.points.data(), 1, size, f);
  std::fclose(f);
  if (got != size) return core::ioError("short read of velodyne scan " + file.string());
  return cloud;
}

void finish(core::PointCloud* cloud, ScanReadStats* stats) {
  ScanReadStats local;
  local.points_in_file = cloud->points.size();
  if (!allFinite(cloud->points)) local.dropped_nonfinite = dropNonFinite(cloud);
  if (stats) *stats = local;
}

}  // namespace

core::Expected<core::PointCloud> readVelodyneBin(const std::filesystem::path& file,
                                                 ScanReadStats* stats) {
  auto cloud = readBinRaw(file);
  if (!cloud) return cloud.status();
  finish(&cloud.value(), stats);
  return cloud;
}

core::Status readLabels(const std::filesystem::path& file, core::PointCloud* cloud) {
  if (cloud == nullptr) return core::invalidArgument("readLabels: cloud must not be null");
  std::error_code ec;
  const auto size = std::filesystem::file_size(file, ec);
  if (ec) return core::notFound("label file " + file.string() + ": " + ec.message());
  if (size % 4 != 0) {
    return core::parseError("label file " + file.string() + " has " + std::to_string(size) +
                            " bytes, not a multiple of 4 (one uint32 per point)");
  }
  if (size / 4 != cloud->points.size()) {
    return core::parseError("label file " + file.string() + " has " + std::to_string(size / 4) +
                            " labels but the scan has " + std::to_string(cloud->points.size()) +
                            " points");
  }
  std::vector<std::uint32_t> labels(size / 4);
  std::FILE* f = std::fopen(file.c_str(), "rb");
  if (f == nullptr) return core::ioError("cannot open label file " + file.string());
  const std::size_t got = size == 0 ? 0 : std::fread(labels.data(), 1, size, f);
  std::fclose(f);
  if (got != size) return core::ioError("short read of label file " + file.string());
  cloud->labels = std::move(labels);
  return core::Status::ok();
}

core::Expected<core::PointCloud> readScanWithLabels(const std::filesystem::path& bin,
                                                    const std::filesystem::path& label,
                                                    ScanReadStats* stats) {
  auto cloud = readBinRaw(bin);
  if (!cloud) return cloud.status();
  ORFIELD_RETURN_IF_ERROR(readLabels(label, &cloud.value()));
  finish(&cloud.value(), stats);
  return cloud;
}

std::string encodeVelodyneBin(const core::PointCloud& cloud) {
  std::string bytes(cloud.points.size() * sizeof(core::PointXYZI), '\0');
  if (!bytes.empty()) std::memcpy(bytes.data(), cloud.points.data(), bytes.size());
  return bytes;
}

std::string encodeLabels(const core::PointCloud& cloud) {
  std::string bytes(cloud.labels.size() * 4, '\0');
  if (!bytes.empty()) std::memcpy(bytes.data(), cloud.labels.data(), bytes.size());
  return bytes;
}

}  // namespace orfield::io
