#include "orfield/plan/synthetic_fields.hpp"

#include <algorithm>
#include <cmath>

namespace orfield::plan {
namespace {

struct Nearest {
  Eigen::Vector2d point;    // nearest centreline point [m]
  Eigen::Vector2d tangent;  // unit driving direction there
};

Nearest nearestStraight(const Eigen::Vector2d& p) { return {{p.x(), 0.0}, {1.0, 0.0}}; }

Nearest nearestLeftTurn(const Eigen::Vector2d& p, double j, double r) {
  Nearest best{{std::min(p.x(), j), 0.0}, {1.0, 0.0}};
  double best_d = (p - best.point).squaredNorm();
  const Eigen::Vector2d centre(j, r);
  const Eigen::Vector2d v = p - centre;
  const double alpha = std::clamp(std::atan2(v.y(), v.x()), -M_PI / 2, 0.0);
  const Eigen::Vector2d q = centre + r * Eigen::Vector2d(std::cos(alpha), std::sin(alpha));
  if ((p - q).squaredNorm() < best_d) {
    best = {q, {-std::sin(alpha), std::cos(alpha)}};
    best_d = (p - q).squaredNorm();
  }
  const Eigen::Vector2d b(j + r, std::max(p.y(), r));
  if ((p - b).squaredNorm() < best_d) best = {b, {0.0, 1.0}};
  return best;
}

template <class NearestFn>
core::OrField buildField(const core::GridGeometry& g, const RoadShape& shape, NearestFn nearest) {
  core::OrField field(g);
  for (int r = 0; r < g.rows; ++r) {
    for (int c = 0; c < g.cols; ++c) {
      const Eigen::Vector2d p = g.centreOf({r, c});
      const Nearest n = nearest(p);
      const Eigen::Vector2d to_road = n.point - p;
      const double d = to_road.norm();
      Eigen::Vector2d v = n.tangent;
      if (d > shape.half_width_m && shape.pull_m > 0.0) {
        const double k = std::min(1.0, (d - shape.half_width_m) / shape.pull_m);
        v = (n.tangent + k * to_road / d).normalized();
      }
      field.at({r, c}) = v.cast<float>();
    }
  }
  return field;
}

template <class NearestFn>
core::Grid<std::uint8_t> buildFree(const core::GridGeometry& g, const RoadShape& shape,
                                   NearestFn nearest) {
  core::Grid<std::uint8_t> free(g, 0);
  for (int r = 0; r < g.rows; ++r) {
    for (int c = 0; c < g.cols; ++c) {
      const Eigen::Vector2d p = g.centreOf({r, c});
      free.at(r, c) = (nearest(p).point - p).norm() <= shape.half_width_m ? 1 : 0;
    }
  }
  return free;
}

}  // namespace

core::OrField straightCorridorField(const core::GridGeometry& geometry, const RoadShape& shape) {
  return buildField(geometry, shape, nearestStraight);
}

core::OrField leftTurnField(const core::GridGeometry& geometry, double junction_m,
                            double turn_radius_m, const RoadShape& shape) {
  return buildField(geometry, shape, [&](const Eigen::Vector2d& p) {
    return nearestLeftTurn(p, junction_m, turn_radius_m);
  });
}

core::Grid<std::uint8_t> straightCorridorFreeSpace(const core::GridGeometry& geometry,
                                                   const RoadShape& shape) {
  return buildFree(geometry, shape, nearestStraight);
}

core::Grid<std::uint8_t> leftTurnFreeSpace(const core::GridGeometry& geometry, double junction_m,
                                           double turn_radius_m, const RoadShape& shape) {
  return buildFree(geometry, shape, [&](const Eigen::Vector2d& p) {
    return nearestLeftTurn(p, junction_m, turn_radius_m);
  });
}

}  // namespace orfield::plan
