#include "orfield/eval/ground_truth.hpp"

#include <cmath>

#include "orfield/observe/route_window.hpp"

namespace orfield::eval {
namespace {

// Index (into points) of the first RDP vertex, after the first point, sharper than uturn_cos.
std::size_t firstUTurn(const std::vector<Eigen::Vector2d>& points, const GroundTruthParams& p) {
  if (points.size() < 3) return points.size();
  const auto keep = observe::rdpIndices(points, p.rdp_epsilon_m);
  for (std::size_t i = 1; i + 1 < keep.size(); ++i) {
    const Eigen::Vector2d in = points[keep[i]] - points[keep[i - 1]];
    const Eigen::Vector2d out = points[keep[i + 1]] - points[keep[i]];
    if (in.norm() > 0.0 && out.norm() > 0.0 &&
        in.normalized().dot(out.normalized()) < p.uturn_cos) {
      return keep[i];
    }
  }
  return points.size();
}

double arcLength(const std::vector<Eigen::Vector2d>& points, std::size_t end) {
  double s = 0.0;
  for (std::size_t i = 1; i <= end && i < points.size(); ++i)
    s += (points[i] - points[i - 1]).norm();
  return s;
}

}  // namespace

core::Path futureTrajectory(const std::vector<core::Pose2>& poses, std::size_t index,
                            const GroundTruthParams& params) {
  core::Path out;
  if (index >= poses.size()) return out;
  const core::Pose2 to_ego = poses[index].inverse();
  auto inWindow = [&](const Eigen::Vector2d& p) {
    return std::abs(p.x()) < params.window_half_m && std::abs(p.y()) < params.window_half_m;
  };
  std::vector<Eigen::Vector2d> future, past;
  for (std::size_t i = index; i < poses.size(); ++i) {
    const Eigen::Vector2d p = to_ego.transform(poses[i].translation());
    if (!inWindow(p)) break;
    future.push_back(p);
  }
  for (std::size_t i = index + 1; i-- > 0;) {
    const Eigen::Vector2d p = to_ego.transform(poses[i].translation());
    if (!inWindow(p)) break;
    past.push_back(p);  // from the ego backwards
  }
  std::size_t end = firstUTurn(future, params);
  if (end < future.size()) future.resize(end + 1);
  const std::size_t past_turn = firstUTurn(past, params);
  if (past_turn < past.size()) {
    const double limit = arcLength(past, past_turn);
    double s = 0.0;
    std::size_t i = 1;
    for (; i < future.size(); ++i) {
      s += (future[i] - future[i - 1]).norm();
      if (s > limit) break;
    }
    future.resize(std::min(future.size(), i));
  }
  out.points = std::move(future);
  return out;
}

}  // namespace orfield::eval
