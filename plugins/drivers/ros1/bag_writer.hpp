// BagWriter: writes what a vehicle would publish into a rosbag: one sensor_msgs/PointCloud2 per
// scan (Velodyne layout x y z intensity ring time, plus the SemanticKITTI `label` where known),
// tf map -> base_link per scan and the static base_link -> lidar, optionally nav_msgs/Odometry,
// the route as a nav_msgs/Path in the map frame and GPS fixes as sensor_msgs/NavSatFix. No ROS type
// in this header (C++20 callers).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "ros1_types.hpp"

namespace orfield::ros1 {

struct BagWriterOptions {
  std::string points_topic = "/points";
  std::string route_topic = "/route";
  std::string odometry_topic;         // empty: no odometry, tf only
  std::string navsat_topic = "/fix";  // where writeFix() writes sensor_msgs/NavSatFix
  std::string map_frame = "map";
  std::string base_frame = "base_link";
  std::string lidar_frame = "velodyne";
  Eigen::Isometry3d base_to_lidar = Eigen::Isometry3d::Identity();  // lidar pose in base_link
};

class BagWriter {
 public:
  static std::string open(const std::string& path, const BagWriterOptions& options,
                          std::unique_ptr<BagWriter>* out);
  ~BagWriter();
  BagWriter(const BagWriter&) = delete;
  BagWriter& operator=(const BagWriter&) = delete;

  // `stamp_s` > 0 (rosbag refuses time 0). Errors name the file.
  std::string writeRoute(double stamp_s, const Route& route);
  // One scan: lidar pose in the map frame; 4 floats per point; labels empty or one per point.
  std::string writeScan(double stamp_s, const Eigen::Isometry3d& map_to_lidar,
                        const std::vector<float>& xyzi, const std::vector<std::uint32_t>& labels);
  // One sensor_msgs/NavSatFix (STATUS_FIX) on navsat_topic, frame base_frame.
  std::string writeFix(const Fix& fix);
  std::string close();

 private:
  BagWriter();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace orfield::ros1
