// KittiSequence: one sequence of the SemanticKITTI layout (ROOT/sequences/NN/ with velodyne/,
// labels/, poses.txt, calib.txt, times.txt, guidance_osm.txt), opened and checked once. Scans and
// labels are optional (route-only sequences such as KITTI 08); poses are LiDAR poses in the LiDAR
// frame of scan 0 [m, rad].
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "orfield/core/expected.hpp"
#include "orfield/core/path.hpp"
#include "orfield/core/point_cloud.hpp"
#include "orfield/core/pose.hpp"
#include "orfield/export.hpp"
#include "orfield/io/kitti_scan.hpp"
#include "orfield/io/kitti_sequence.hpp"

namespace orfield::io {

class ORFIELD_API KittiSequence {
 public:
  // `dir` is the sequence folder itself (…/sequences/08). poses.txt and calib.txt are required;
  // times.txt, velodyne/, labels/ and guidance_osm.txt are optional but must agree in count.
  static core::Expected<KittiSequence> open(const std::filesystem::path& dir);

  const std::filesystem::path& dir() const { return dir_; }
  std::size_t size() const { return poses_.size(); }
  bool hasScans() const { return scan_count_ > 0; }
  bool hasLabels() const { return label_count_ > 0; }
  std::size_t scanCount() const { return scan_count_; }  // scans are frames 0..scanCount()-1
  const std::vector<core::Pose3>& poses() const { return poses_; }
  const std::vector<double>& times() const { return times_; }  // 0.1 s steps when absent
  const std::optional<core::Path>& route() const { return route_; }
  const KittiCalib& calib() const { return calib_; }

  std::filesystem::path scanPath(std::size_t index) const;
  std::filesystem::path labelPath(std::size_t index) const;
  // The scan of frame `index` (with labels when the sequence has them); non-finite points are
  // removed and counted in *stats when given.
  core::Expected<core::PointCloud> readScan(std::size_t index,
                                            ScanReadStats* stats = nullptr) const;

 private:
  std::filesystem::path dir_;
  KittiCalib calib_;
  std::vector<core::Pose3> poses_;
  std::vector<double> times_;
  std::optional<core::Path> route_;
  std::size_t scan_count_ = 0;
  std::size_t label_count_ = 0;
};

}  // namespace orfield::io
