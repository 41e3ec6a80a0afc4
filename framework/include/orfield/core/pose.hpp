// Poses. Pose2 is an SE(2) pose (x, y in metres, yaw in radians, 0 = +x, counter-clockwise, as
// REP-103); Pose3 is an SE(3) pose as an Eigen isometry. Both map child-frame points into the
// parent frame: p_parent = pose * p_child.
#pragma once

#include <Eigen/Geometry>
#include <cmath>

#include "orfield/export.hpp"

namespace orfield::core {

using Pose3 = Eigen::Isometry3d;

// Wraps an angle to (-pi, pi].
ORFIELD_API double wrapAngle(double angle_rad);

struct ORFIELD_API Pose2 {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;

  Eigen::Vector2d translation() const { return {x, y}; }
  Eigen::Vector2d heading() const { return {std::cos(yaw), std::sin(yaw)}; }
  Eigen::Matrix2d rotation() const {
    const double c = std::cos(yaw), s = std::sin(yaw);
    Eigen::Matrix2d r;
    r << c, -s, s, c;
    return r;
  }

  Eigen::Vector2d transform(const Eigen::Vector2d& p) const {
    return rotation() * p + translation();
  }
  Pose2 inverse() const;
  Pose2 operator*(const Pose2& other) const;
};

// The planar part of a 3-D pose: translation x, y and the yaw of the rotated x axis.
ORFIELD_API Pose2 toPose2(const Pose3& pose);
// A 3-D pose at z = 0 with rotation about z only.
ORFIELD_API Pose3 toPose3(const Pose2& pose);

}  // namespace orfield::core
