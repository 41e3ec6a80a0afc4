#include "orfield/eval/fusion.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

namespace orfield::eval {

using Eigen::Vector2d;

namespace {

std::string num(double v) { return std::to_string(v); }

bool finite(const core::Pose2& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.yaw);
}

// The point at arc length `s` >= 0 from the first point of `path`, extended straight along the
// last non-degenerate segment past its end; nullopt for fewer than 2 points, a non-finite point
// or zero length.
std::optional<Vector2d> pointAtArcLength(const std::vector<Vector2d>& pts, double s) {
  if (pts.size() < 2) return std::nullopt;
  for (const Vector2d& p : pts) {
    if (!p.allFinite()) return std::nullopt;
  }
  double travelled = 0.0;
  std::optional<std::size_t> last_segment;  // index i of the last segment pts[i] -> pts[i + 1]
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const double len = (pts[i + 1] - pts[i]).norm();
    if (len <= 0.0) continue;
    if (travelled + len >= s) return pts[i] + (s - travelled) / len * (pts[i + 1] - pts[i]);
    travelled += len;
    last_segment = i;
  }
  if (!last_segment) return std::nullopt;
  const Vector2d a = pts[*last_segment], b = pts[*last_segment + 1];
  return b + (s - travelled) * (b - a).normalized();
}

}  // namespace

core::Status FusionParams::validate() const {
  if (!(lookahead_m > 0.0) || !std::isfinite(lookahead_m)) {
    return core::invalidArgument("lookahead_m = " + num(lookahead_m) + " must be finite and > 0");
  }
  if (window_steps < 1 || window_steps > 1000) {
    return core::invalidArgument("window_steps = " + std::to_string(window_steps) +
                                 " must be in [1, 1000]");
  }
  if (!(prior_variance_m2 > 0.0) || !std::isfinite(prior_variance_m2)) {
    return core::invalidArgument("prior_variance_m2 = " + num(prior_variance_m2) +
                                 " must be finite and > 0");
  }
  if (!(variance_growth_m2_per_m >= 0.0) || !std::isfinite(variance_growth_m2_per_m)) {
    return core::invalidArgument("variance_growth_m2_per_m = " + num(variance_growth_m2_per_m) +
                                 " must be finite and >= 0");
  }
  return core::Status::ok();
}

namespace {

template <class T>
core::Status readKey(const YAML::Node& node, const std::string& key, T* out) {
  const YAML::Node v = node[key];
  if (!v) return core::Status::ok();
  try {
    *out = v.as<T>();
  } catch (const YAML::Exception&) {
    return core::invalidArgument("fusion." + key + " has the wrong type (a number is expected)");
  }
  return core::Status::ok();
}

}  // namespace

core::Expected<FusionParams> FusionParams::fromYaml(const YAML::Node& node) {
  FusionParams p;
  if (!node || node.IsNull()) return p;
  if (!node.IsMap()) return core::invalidArgument("fusion: a map of parameters is expected");
  for (const auto& kv : node) {
    const std::string k = kv.first.as<std::string>();
    if (k != "lookahead_m" && k != "window_steps" && k != "prior_variance_m2" &&
        k != "variance_growth_m2_per_m") {
      return core::invalidArgument("fusion." + k +
                                   " is not a known key (lookahead_m, window_steps, "
                                   "prior_variance_m2, variance_growth_m2_per_m)");
    }
  }
  ORFIELD_RETURN_IF_ERROR(readKey(node, "lookahead_m", &p.lookahead_m));
  ORFIELD_RETURN_IF_ERROR(readKey(node, "window_steps", &p.window_steps));
  ORFIELD_RETURN_IF_ERROR(readKey(node, "prior_variance_m2", &p.prior_variance_m2));
  ORFIELD_RETURN_IF_ERROR(readKey(node, "variance_growth_m2_per_m", &p.variance_growth_m2_per_m));
  ORFIELD_RETURN_IF_ERROR(p.validate().withContext("fusion"));
  return p;
}

YAML::Node FusionParams::toYaml() const {
  YAML::Node n(YAML::NodeType::Map);
  n["lookahead_m"] = lookahead_m;
  n["window_steps"] = window_steps;
  n["prior_variance_m2"] = prior_variance_m2;
  n["variance_growth_m2_per_m"] = variance_growth_m2_per_m;
  return n;
}

FusedTrajectory fuseTrajectory(const std::vector<PlanStep>& steps, const FusionParams& params) {
  FusedTrajectory out;
  if (!params.validate().isOk()) {
    out.skipped = static_cast<int>(steps.size());
    return out;
  }
  const std::size_t k = static_cast<std::size_t>(params.window_steps);
  std::vector<Vector2d> plan_map;
  for (std::size_t t = 0; t < steps.size(); ++t) {
    if (!finite(steps[t].ego_in_map)) {
      ++out.skipped;
      continue;
    }
    const std::size_t first = t + 1 >= k ? t + 1 - k : 0;
    Vector2d weighted_sum = Vector2d::Zero();
    double weight_sum = 0.0;
    // Walk back from t so that d_st accumulates the driven distance step by step.
    double d_st = 0.0;
    for (std::size_t s = t + 1; s-- > first;) {
      if (s < t) {
        d_st += (steps[s + 1].ego_in_map.translation() - steps[s].ego_in_map.translation()).norm();
      }
      if (!std::isfinite(d_st)) break;
      const PlanStep& step = steps[s];
      plan_map.clear();
      for (const Vector2d& p : step.plan_ego.points)
        plan_map.push_back(step.ego_in_map.transform(p));
      const double ahead = d_st + params.lookahead_m;
      const std::optional<Vector2d> candidate = pointAtArcLength(plan_map, ahead);
      if (!candidate || !candidate->allFinite()) continue;
      const double variance = params.prior_variance_m2 + params.variance_growth_m2_per_m * ahead;
      weighted_sum += *candidate / variance;
      weight_sum += 1.0 / variance;
    }
    if (weight_sum <= 0.0) {
      ++out.skipped;
      continue;
    }
    out.waypoints_map.points.push_back(weighted_sum / weight_sum);
    out.frames.push_back(steps[t].frame);
  }
  return out;
}

}  // namespace orfield::eval
