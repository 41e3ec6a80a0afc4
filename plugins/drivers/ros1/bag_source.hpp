// BagSource: a rosbag read directly (no ROS master): the scans of `points_topic` in bag order,
// each with its pose at its header stamp (tf or odometry in the bag) and the bag's route (the
// last nav_msgs/Path on `route_topic`, in the map frame), and its GPS fixes (`navsat_topic`). The
// header has no ROS type, so the C++20 plugin can hold one; the implementation is C++17.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ros1_types.hpp"

namespace orfield::ros1 {

class BagSource {
 public:
  // Opens the bag, reads its tf / odometry / route and the stamps of its scans. Returns an
  // empty string on success, else the reason naming the file and the topic.
  static std::string open(const std::string& path, const SourceOptions& options,
                          std::unique_ptr<BagSource>* out);
  ~BagSource();
  BagSource(const BagSource&) = delete;
  BagSource& operator=(const BagSource&) = delete;

  std::size_t size() const;                   // scans on points_topic
  const std::vector<double>& stamps() const;  // header stamps of the scans [s]
  // The pose of scan i in the map frame, or nullopt with *error naming why.
  std::optional<Eigen::Isometry3d> pose(std::size_t i, std::string* error) const;
  const std::optional<Route>& route() const;
  // The GPS fixes on navsat_topic (sensor_msgs/NavSatFix with a fix), by stamp; empty when the
  // topic is not set.
  const std::vector<Fix>& fixes() const;
  // Reads and converts scan i (sequential reads are cheap; another index re-opens the view).
  std::string read(std::size_t i, Scan* scan);

 private:
  BagSource();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace orfield::ros1
