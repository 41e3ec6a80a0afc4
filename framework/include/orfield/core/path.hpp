// Path and Trajectory. A Path is a polyline of metric points (body frame of the frame it belongs
// to unless stated otherwise); a Trajectory adds a heading and a time stamp to each point.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "orfield/core/pose.hpp"
#include "orfield/export.hpp"

namespace orfield::core {

struct ORFIELD_API Path {
  std::vector<Eigen::Vector2d> points;

  bool empty() const { return points.empty(); }
  std::size_t size() const { return points.size(); }
  // Sum of segment lengths [m].
  double lengthM() const;
};

// Points every `step_m` metres of arc length, first and last point kept. step_m must be > 0.
ORFIELD_API Path resampleByArcLength(const Path& path, double step_m);

struct ORFIELD_API Trajectory {
  std::vector<Pose2> poses;
  std::vector<double> stamps_s;  // empty, or one per pose [s]

  bool empty() const { return poses.empty(); }
  Path toPath() const;
};

}  // namespace orfield::core
