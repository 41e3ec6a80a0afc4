#include "orfield/sim/intervention_monitor.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace orfield::sim {
namespace {

struct Field {
  const char* key;
  double InterventionParams::*value;
  double min, max;
};
constexpr Field kFields[] = {
    {"off_route_m", &InterventionParams::off_route_m, 0.5, 100.0},
    {"no_progress_s", &InterventionParams::no_progress_s, 1.0, 3600.0},
    {"min_progress_m", &InterventionParams::min_progress_m, 0.1, 100.0},
    {"resume_ahead_m", &InterventionParams::resume_ahead_m, 0.0, 200.0},
    {"search_back_m", &InterventionParams::search_back_m, 0.0, 500.0},
    {"search_ahead_m", &InterventionParams::search_ahead_m, 1.0, 500.0},
    {"car_front_m", &InterventionParams::car_front_m, 0.0, 20.0},
    {"car_rear_m", &InterventionParams::car_rear_m, 0.0, 20.0},
    {"car_half_width_m", &InterventionParams::car_half_width_m, 0.1, 5.0},
};

std::string metres(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f m", v);
  return buf;
}

}  // namespace

core::Status InterventionParams::validate() const {
  for (const Field& f : kFields) {
    const double v = this->*f.value;
    if (!(std::isfinite(v) && v >= f.min && v <= f.max)) {
      return core::invalidArgument("interventions." + std::string(f.key) + " = " +
                                   std::to_string(v) + ": must be in [" + std::to_string(f.min) +
                                   ", " + std::to_string(f.max) + "]");
    }
  }
  return core::Status::ok();
}

core::Expected<InterventionParams> InterventionParams::fromYaml(const YAML::Node& node,
                                                                const std::string& origin) {
  InterventionParams p;
  if (!node) return p;
  if (!node.IsMap()) return core::invalidArgument(origin + ": interventions must be a map");
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    const Field* f = std::find_if(std::begin(kFields), std::end(kFields),
                                  [&](const Field& x) { return key == x.key; });
    if (f == std::end(kFields))
      return core::invalidArgument(origin + ": unknown key interventions." + key);
    try {
      p.*(f->value) = kv.second.as<double>();
    } catch (const YAML::Exception&) {
      return core::invalidArgument(origin + ": interventions." + key + " must be a number");
    }
  }
  ORFIELD_RETURN_IF_ERROR(p.validate().withContext(origin));
  return p;
}

ReferenceTrack::ReferenceTrack(const core::Path& reference_map)
    : path_(reference_map.size() >= 2 ? core::resampleByArcLength(reference_map, 0.5)
                                      : reference_map) {
  double s = 0.0;
  for (std::size_t i = 0; i < path_.size(); ++i) {
    if (i > 0) s += (path_.points[i] - path_.points[i - 1]).norm();
    s_.push_back(s);
  }
}

ReferenceTrack::Projection ReferenceTrack::project(const Eigen::Vector2d& p, double around_s,
                                                   double back_m, double ahead_m) const {
  Projection best{around_s, std::numeric_limits<double>::infinity()};
  const auto lo = std::lower_bound(s_.begin(), s_.end(), around_s - back_m) - s_.begin();
  for (std::size_t i = static_cast<std::size_t>(lo); i < s_.size() && s_[i] <= around_s + ahead_m;
       ++i) {
    const double d = (path_.points[i] - p).norm();
    if (d < best.distance_m) best = {s_[i], d};
  }
  return best;
}

core::Pose2 ReferenceTrack::poseAt(double s_m) const {
  if (path_.size() < 2)
    return path_.empty() ? core::Pose2{}
                         : core::Pose2{path_.points[0].x(), path_.points[0].y(), 0.0};
  const std::size_t i = std::min<std::size_t>(
      path_.size() - 2,
      static_cast<std::size_t>(std::upper_bound(s_.begin(), s_.end(), s_m) - s_.begin()) - 1);
  const Eigen::Vector2d a = path_.points[i], d = path_.points[i + 1] - a;
  const double t = std::clamp((s_m - s_[i]) / std::max(1e-9, s_[i + 1] - s_[i]), 0.0, 1.0);
  const Eigen::Vector2d q = a + t * d;
  return {q.x(), q.y(), std::atan2(d.y(), d.x())};
}

InterventionMonitor::InterventionMonitor(InterventionParams params, const ReferenceTrack& reference,
                                         double start_s_m)
    : params_(params),
      reference_(reference),
      progress_s_(start_s_m),
      last_progress_s_(start_s_m),
      resume_(reference.poseAt(start_s_m)) {}

bool InterventionMonitor::finished() const { return progress_s_ >= reference_.lengthM() - 3.0; }

std::optional<std::string> InterventionMonitor::footprintFailure(const core::Pose2& car,
                                                                 const DriveWorld& world,
                                                                 std::string* detail) const {
  const double f = params_.car_front_m, r = -params_.car_rear_m, w = params_.car_half_width_m;
  const Eigen::Vector2d corners[] = {
      {f, w}, {f, -w}, {r, w}, {r, -w}, {f, 0.0}, {0.5 * (f + r), w}, {0.5 * (f + r), -w}};
  for (const Eigen::Vector2d& c : corners) {
    const Eigen::Vector2d m = car.transform(c);
    if (world.occupied && world.occupied(m)) {
      *detail = "footprint on an obstacle at (" + metres(m.x()) + ", " + metres(m.y()) + ")";
      return "collision";
    }
  }
  // Off the road: both axles' centres off the drivable surface (a wheel over the curb is not).
  const Eigen::Vector2d rear = car.translation(), front = car.transform({f - 0.9, 0.0});
  if (world.drivable && !world.drivable(rear) && !world.drivable(front)) {
    *detail = "both axles off the drivable surface";
    return "off_road";
  }
  return std::nullopt;
}

core::Intervention InterventionMonitor::fail(double t_s, const core::Pose2& car, std::string cause,
                                             std::string detail) {
  progress_s_ = std::min(reference_.lengthM(), progress_s_ + params_.resume_ahead_m);
  resume_ = reference_.poseAt(progress_s_);
  last_progress_s_ = progress_s_;
  last_progress_t_ = t_s;
  cross_track_m_ = 0.0;
  return {t_s, car.translation(), std::move(cause), std::move(detail)};
}

std::optional<core::Intervention> InterventionMonitor::check(double t_s, const core::Pose2& car,
                                                             const DriveWorld& world) {
  const ReferenceTrack::Projection p = reference_.project(
      car.translation(), progress_s_, params_.search_back_m, params_.search_ahead_m);
  cross_track_m_ = p.distance_m;
  std::string detail;
  if (auto cause = footprintFailure(car, world, &detail)) return fail(t_s, car, *cause, detail);
  if (p.distance_m > params_.off_route_m) {
    return fail(t_s, car, "off_route", metres(p.distance_m) + " from the reference");
  }
  progress_s_ = p.s_m;
  if (progress_s_ >= last_progress_s_ + params_.min_progress_m) {
    last_progress_s_ = progress_s_;
    last_progress_t_ = t_s;
  } else if (t_s - last_progress_t_ > params_.no_progress_s) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "less than %.1f m of progress in %.0f s", params_.min_progress_m,
                  params_.no_progress_s);
    return fail(t_s, car, "no_progress", buf);
  }
  return std::nullopt;
}

}  // namespace orfield::sim
