#include "orfield/io/kitti_sequence_reader.hpp"

#include <cstdio>

#include "orfield/io/kitti_scan.hpp"

namespace orfield::io {
namespace {

std::filesystem::path numbered(const std::filesystem::path& dir, std::size_t index,
                               const char* ext) {
  char name[32];
  std::snprintf(name, sizeof(name), "%06zu%s", index, ext);
  return dir / name;
}

// Files NNNNNN<ext> in `dir` must be numbered 0..n-1 without gaps; returns n.
core::Expected<std::size_t> countNumbered(const std::filesystem::path& dir, const char* ext) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return std::size_t{0};
  std::size_t n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    if (entry.path().extension() == ext) ++n;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::filesystem::exists(numbered(dir, i, ext), ec)) {
      return core::parseError(dir.string() + " has " + std::to_string(n) + " " + ext +
                              " files but " + numbered(dir, i, ext).filename().string() +
                              " is missing (files must be numbered 0.." + std::to_string(n - 1) +
                              ")");
    }
  }
  return n;
}

}  // namespace

core::Expected<KittiSequence> KittiSequence::open(const std::filesystem::path& dir) {
  KittiSequence seq;
  seq.dir_ = dir;
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) {
    return core::notFound("sequence folder " + dir.string() + " does not exist");
  }
  auto calib = readCalib(dir / "calib.txt");
  if (!calib) return calib.status();
  seq.calib_ = *calib;
  auto cam = readPoses(dir / "poses.txt");
  if (!cam) return cam.status();
  seq.poses_ = cameraToLidarPoses(*cam, seq.calib_.tr);

  if (std::filesystem::exists(dir / "times.txt", ec)) {
    auto times = readTimes(dir / "times.txt");
    if (!times) return times.status();
    if (times->size() != seq.poses_.size()) {
      return core::parseError(
          (dir / "times.txt").string() + " has " + std::to_string(times->size()) + " times but " +
          (dir / "poses.txt").string() + " has " + std::to_string(seq.poses_.size()) + " poses");
    }
    seq.times_ = std::move(*times);
  } else {
    seq.times_.resize(seq.poses_.size());
    for (std::size_t i = 0; i < seq.times_.size(); ++i)
      seq.times_[i] = 0.1 * static_cast<double>(i);
  }

  auto scans = countNumbered(dir / "velodyne", ".bin");
  if (!scans) return scans.status();
  seq.scan_count_ = *scans;
  if (seq.scan_count_ > seq.poses_.size()) {
    return core::parseError((dir / "poses.txt").string() + " has " +
                            std::to_string(seq.poses_.size()) + " poses, fewer than the " +
                            std::to_string(seq.scan_count_) + " scans in " +
                            (dir / "velodyne").string());
  }
  auto labels = countNumbered(dir / "labels", ".label");
  if (!labels) return labels.status();
  seq.label_count_ = *labels;
  if (seq.label_count_ > 0 && seq.label_count_ != seq.scan_count_) {
    return core::parseError((dir / "labels").string() + " has " + std::to_string(seq.label_count_) +
                            " label files but " + (dir / "velodyne").string() + " has " +
                            std::to_string(seq.scan_count_) + " scans");
  }
  if (std::filesystem::exists(dir / "guidance_osm.txt", ec)) {
    auto route = readGuidance(dir / "guidance_osm.txt");
    if (!route) return route.status();
    seq.route_ = std::move(*route);
  }
  return seq;
}

std::filesystem::path KittiSequence::scanPath(std::size_t index) const {
  return numbered(dir_ / "velodyne", index, ".bin");
}

std::filesystem::path KittiSequence::labelPath(std::size_t index) const {
  return numbered(dir_ / "labels", index, ".label");
}

core::Expected<core::PointCloud> KittiSequence::readScan(std::size_t index,
                                                         ScanReadStats* stats) const {
  if (index >= scan_count_) {
    return core::Status(core::StatusCode::kOutOfRange, "frame " + std::to_string(index) +
                                                           " has no scan in " +
                                                           (dir_ / "velodyne").string() + " (" +
                                                           std::to_string(scan_count_) + " scans)");
  }
  if (label_count_ > 0) return readScanWithLabels(scanPath(index), labelPath(index), stats);
  return readVelodyneBin(scanPath(index), stats);
}

}  // namespace orfield::io
