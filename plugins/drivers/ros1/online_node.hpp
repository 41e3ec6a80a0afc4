// OnlineNode: the ros1 driver's live side. Joins the ROS master (ROS_MASTER_URI), subscribes to
// the scans (newest kept: a scan that arrives while the previous one is being planned replaces
// it and counts as dropped), tf or odometry, the route and GPS fixes, and publishes the planned
// path, the field arrows, the free-space grid and the status. Callbacks run on an AsyncSpinner;
// next() waits on them. No ROS type in this header (the C++20 plugin holds one); C++17 inside.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ros1_types.hpp"

namespace orfield::ros1 {

struct OnlineOptions {
  SourceOptions source;
  std::string node_name = "orfield";
  std::string path_topic = "/orfield/path";
  std::string markers_topic = "/orfield/field_markers";
  std::string grid_topic = "/orfield/free_space";
  std::string status_topic = "/orfield/status";
  int points_queue = 1;
  int odometry_queue = 50;
  int publish_queue = 2;
  double message_timeout_s = 0.5;  // next() waits this long for a scan
  double pose_timeout_s = 0.1;     // and this long for the scan's pose
  double master_timeout_s = 2.0;   // joining the master
};

enum class WaitResult { kScan, kTimeout, kError };

struct LiveScan {
  Scan scan;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // lidar in the map frame
  std::optional<Route> route;                              // the newest route message
  std::vector<Fix> fixes;     // GPS fixes (navsat_topic) received since the previous next()
  std::int64_t received = 0;  // scans received so far, this one included
};

class OnlineNode {
 public:
  static std::string create(const OnlineOptions& options, std::unique_ptr<OnlineNode>* out);
  ~OnlineNode();
  OnlineNode(const OnlineNode&) = delete;
  OnlineNode& operator=(const OnlineNode&) = delete;

  // Waits for the next scan and its pose; *message says why on kTimeout / kError.
  WaitResult next(LiveScan* out, std::string* message);

  // 2-D poses (x, y, yaw) in `frame`, stamped `stamp` (the scan's); empty = a stop.
  std::string publishPath(const Stamp& stamp, const std::string& frame,
                          const std::vector<Eigen::Vector3d>& poses);
  std::string publishMarkers(const Stamp& stamp, const std::string& frame,
                             const std::vector<Arrow>& arrows, double length_m);
  std::string publishGrid(const Stamp& stamp, const std::string& frame, const GridMsg& grid);
  std::string publishStatus(const std::string& json);

 private:
  OnlineNode();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace orfield::ros1
