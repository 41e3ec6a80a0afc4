// Cubic Bezier curves in the plane (metres): evaluation and sampling into a polyline.
#pragma once

#include <Eigen/Core>
#include <array>

#include "orfield/core/path.hpp"
#include "orfield/export.hpp"

namespace orfield::plan {

struct CubicBezier {
  std::array<Eigen::Vector2d, 4> p;  // P0 (start), P1, P2, P3 (end)

  Eigen::Vector2d at(double t) const {
    const double s = 1.0 - t;
    return s * s * s * p[0] + 3.0 * s * s * t * p[1] + 3.0 * s * t * t * p[2] + t * t * t * p[3];
  }
  Eigen::Vector2d derivative(double t) const {
    const double s = 1.0 - t;
    return 3.0 * s * s * (p[1] - p[0]) + 6.0 * s * t * (p[2] - p[1]) + 3.0 * t * t * (p[3] - p[2]);
  }

  // From start to end with unit tangents (zero tangent: that control point sits on its end
  // point) and control distance `control_ratio` times the chord.
  static CubicBezier fromTangents(const Eigen::Vector2d& start,
                                  const Eigen::Vector2d& start_tangent, const Eigen::Vector2d& end,
                                  const Eigen::Vector2d& end_tangent, double control_ratio) {
    const double d = (end - start).norm() * control_ratio;
    return {{start, start + start_tangent * d, end - end_tangent * d, end}};
  }
};

// `segments` + 1 points at uniform t (segments >= 1).
ORFIELD_API core::Path sampleBezier(const CubicBezier& curve, int segments);

}  // namespace orfield::plan
