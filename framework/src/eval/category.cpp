#include "orfield/eval/category.hpp"

#include <cmath>

#include "orfield/core/pose.hpp"
#include "orfield/observe/route_window.hpp"

namespace orfield::eval {

std::string_view categoryName(Category c) {
  switch (c) {
    case Category::kKeepStraight:
      return "keep_straight";
    case Category::kTurnLeft:
      return "turn_left";
    case Category::kTurnRight:
      return "turn_right";
    case Category::kUTurnLeft:
      return "uturn_left";
    case Category::kUTurnRight:
      return "uturn_right";
  }
  return "unknown";
}

Category categorizeHeadingChange(double delta_rad) {
  const double d = core::wrapAngle(delta_rad);
  if (std::abs(d) < M_PI / 4) return Category::kKeepStraight;
  if (d >= 3 * M_PI / 4) return Category::kUTurnLeft;
  if (d >= M_PI / 4) return Category::kTurnLeft;
  if (d < -3 * M_PI / 4) return Category::kUTurnRight;
  return Category::kTurnRight;
}

Category categorizeRoute(const core::Path& route, std::size_t ego_index, double rdp_epsilon_m) {
  if (route.size() < 2) return Category::kKeepStraight;
  const auto keep = observe::rdpIndices(route.points, rdp_epsilon_m);
  if (keep.size() < 2) return Category::kKeepStraight;
  // First kept vertex at or after the ego, but never the last one (a segment must follow).
  std::size_t first = 0;
  while (first + 2 < keep.size() && keep[first] < ego_index) ++first;
  const Eigen::Vector2d start = route.points[keep[first + 1]] - route.points[keep[first]];
  const Eigen::Vector2d end = route.points[keep.back()] - route.points[keep[keep.size() - 2]];
  if (start.norm() <= 0.0 || end.norm() <= 0.0) return Category::kKeepStraight;
  const double delta = std::atan2(end.y(), end.x()) - std::atan2(start.y(), start.x());
  return categorizeHeadingChange(delta);
}

std::string observationCategory(const core::Observation& observation) {
  if (observation.route_window.size() < 2) return "unknown";
  return std::string(
      categoryName(categorizeRoute(observation.route_window, observation.route_matched)));
}

}  // namespace orfield::eval
