#include "orfield/sim/vehicle.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace orfield::sim {
namespace {

struct Field {
  const char* key;
  double VehicleParams::*value;
  double min, max;  // inclusive
};
constexpr Field kFields[] = {
    {"wheelbase_m", &VehicleParams::wheelbase_m, 0.5, 10.0},
    {"max_steer_deg", &VehicleParams::max_steer_deg, 5.0, 70.0},
    {"max_steer_rate_deg_s", &VehicleParams::max_steer_rate_deg_s, 1.0, 1000.0},
    {"max_speed_mps", &VehicleParams::max_speed_mps, 0.5, 40.0},
    {"accel_mps2", &VehicleParams::accel_mps2, 0.1, 10.0},
    {"decel_mps2", &VehicleParams::decel_mps2, 0.1, 12.0},
    {"lateral_accel_mps2", &VehicleParams::lateral_accel_mps2, 0.1, 10.0},
    {"lookahead_m", &VehicleParams::lookahead_m, 0.5, 50.0},
    {"lookahead_s", &VehicleParams::lookahead_s, 0.0, 10.0},
};

// The point of `path` at arc length `s` from point `from` along it (the last point past the end).
Eigen::Vector2d pointAlong(const core::Path& path, std::size_t from, const Eigen::Vector2d& start,
                           double s) {
  Eigen::Vector2d prev = start;
  for (std::size_t i = from + 1; i < path.size(); ++i) {
    const double seg = (path.points[i] - prev).norm();
    if (seg >= s && seg > 0.0) return prev + (path.points[i] - prev) * (s / seg);
    s -= seg;
    prev = path.points[i];
  }
  return path.points.back();
}

// The projection of `p` on the segments of `path` from `hint` on (a few segments back too).
std::pair<std::size_t, Eigen::Vector2d> project(const core::Path& path, std::size_t hint,
                                                const Eigen::Vector2d& p) {
  std::size_t best = hint;
  Eigen::Vector2d best_q = path.points[std::min(hint, path.size() - 1)];
  double best_d = std::numeric_limits<double>::infinity();
  const std::size_t lo = hint > 5 ? hint - 5 : 0;
  for (std::size_t i = lo; i + 1 < path.size(); ++i) {
    const Eigen::Vector2d a = path.points[i], ab = path.points[i + 1] - a;
    const double t = std::clamp((p - a).dot(ab) / std::max(1e-12, ab.squaredNorm()), 0.0, 1.0);
    const Eigen::Vector2d q = a + t * ab;
    const double d = (q - p).squaredNorm();
    if (d < best_d) best_d = d, best = i, best_q = q;
  }
  return {best, best_q};
}

}  // namespace

core::Status VehicleParams::validate() const {
  for (const Field& f : kFields) {
    const double v = this->*f.value;
    if (!(std::isfinite(v) && v >= f.min && v <= f.max)) {
      return core::invalidArgument("vehicle." + std::string(f.key) + " = " + std::to_string(v) +
                                   ": must be in [" + std::to_string(f.min) + ", " +
                                   std::to_string(f.max) + "]");
    }
  }
  return core::Status::ok();
}

core::Expected<VehicleParams> VehicleParams::fromYaml(const YAML::Node& node,
                                                      const std::string& origin) {
  VehicleParams p;
  if (!node) return p;
  if (!node.IsMap()) return core::invalidArgument(origin + ": vehicle must be a map");
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    const Field* f = std::find_if(std::begin(kFields), std::end(kFields),
                                  [&](const Field& x) { return key == x.key; });
    if (f == std::end(kFields))
      return core::invalidArgument(origin + ": unknown key vehicle." + key);
    try {
      p.*(f->value) = kv.second.as<double>();
    } catch (const YAML::Exception&) {
      return core::invalidArgument(origin + ": vehicle." + key + " must be a number");
    }
  }
  ORFIELD_RETURN_IF_ERROR(p.validate().withContext(origin));
  return p;
}

Vehicle::Vehicle(VehicleParams params, core::Pose2 pose) : params_(params), pose_(pose) {}

void Vehicle::schedulePlan(core::Path plan_map, double available_s) {
  pending_.push_back({std::move(plan_map), available_s});
}

void Vehicle::reset(const core::Pose2& pose) {
  pose_ = pose;
  speed_ = 0.0;
  steer_ = 0.0;
  plan_ = {};
  plan_length_m_ = 0.0;
  plan_hint_ = 0;
  pending_.clear();
}

void Vehicle::activateDuePlans() {
  while (!pending_.empty() && pending_.front().available_s <= time_ + 1e-9) {
    plan_ = std::move(pending_.front().plan);
    pending_.pop_front();
    plan_hint_ = 0;
    plan_length_m_ = plan_.size() >= 2 ? plan_.lengthM() : 0.0;
  }
}

double Vehicle::targetSpeed(double curvature) const {
  if (plan_.size() < 2) return 0.0;
  double v = params_.max_speed_mps;
  if (std::abs(curvature) > 1e-6)
    v = std::min(v, std::sqrt(params_.lateral_accel_mps2 / std::abs(curvature)));
  // Stop at the end of the plan: v^2 <= 2 a d on what is left of it.
  const auto [seg, q] = project(plan_, plan_hint_, pose_.translation());
  double left = (plan_.points[std::min(seg + 1, plan_.size() - 1)] - q).norm();
  for (std::size_t i = seg + 1; i + 1 < plan_.size(); ++i)
    left += (plan_.points[i + 1] - plan_.points[i]).norm();
  return std::min(v, std::sqrt(2.0 * params_.decel_mps2 * std::max(0.0, left - 0.5)));
}

double Vehicle::pursuitCurvature() {
  if (plan_.size() < 2) return std::tan(steer_) / params_.wheelbase_m;
  const auto [seg, q] = project(plan_, plan_hint_, pose_.translation());
  plan_hint_ = seg;
  const double ahead = std::max(params_.lookahead_m, speed_ * params_.lookahead_s);
  const Eigen::Vector2d target = pose_.inverse().transform(pointAlong(plan_, seg, q, ahead));
  return 2.0 * target.y() / std::max(1e-6, target.squaredNorm());
}

void Vehicle::step(double dt_s) {
  activateDuePlans();
  const double kappa = pursuitCurvature();
  const double max_steer = params_.max_steer_deg * M_PI / 180.0;
  const double wanted = std::clamp(std::atan(kappa * params_.wheelbase_m), -max_steer, max_steer);
  const double rate = params_.max_steer_rate_deg_s * M_PI / 180.0 * dt_s;
  steer_ += std::clamp(wanted - steer_, -rate, rate);
  const double v_target = targetSpeed(kappa);
  speed_ = v_target > speed_ ? std::min(v_target, speed_ + params_.accel_mps2 * dt_s)
                             : std::max(v_target, speed_ - params_.decel_mps2 * dt_s);
  pose_.x += speed_ * std::cos(pose_.yaw) * dt_s;
  pose_.y += speed_ * std::sin(pose_.yaw) * dt_s;
  pose_.yaw = core::wrapAngle(pose_.yaw + speed_ / params_.wheelbase_m * std::tan(steer_) * dt_s);
  time_ += dt_s;
}

}  // namespace orfield::sim
