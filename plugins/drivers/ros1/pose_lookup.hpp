// Ego pose at a scan's stamp, from tf2 (map -> lidar chain) or from nav_msgs/Odometry
// (interpolated between the two messages around the stamp, then the static base -> lidar
// transform from tf). C++17 (ROS 1 headers). Poses map child points into the parent frame.
#pragma once

#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Transform.h>
#include <tf2/buffer_core.h>

#include <string>
#include <vector>

#include "ros1_types.hpp"

namespace orfield::ros1 {

struct StampedPose {
  double stamp_s = 0.0;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
};

Eigen::Isometry3d toEigen(const geometry_msgs::Transform& t);
Eigen::Isometry3d toEigen(const geometry_msgs::Pose& p);
geometry_msgs::Pose toPoseMsg(const Eigen::Isometry3d& pose);

// target <- source at `stamp` (0 = the latest); an error names both frames and tf's reason.
std::string lookupTf(const tf2::BufferCore& buffer, const std::string& target,
                     const std::string& source, const ros::Time& stamp, Eigen::Isometry3d* out);

// `track` sorted by stamp. Interpolates (linear position, slerp rotation) between the neighbours
// of `stamp_s`; outside the track, the nearest pose when it is within `tolerance_s`, else an
// error naming the gap.
std::string interpolatePose(const std::vector<StampedPose>& track, double stamp_s,
                            double tolerance_s, Eigen::Isometry3d* out);

}  // namespace orfield::ros1
