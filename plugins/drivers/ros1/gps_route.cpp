// GpsRoute (see gps_route.hpp).
#include "gps_route.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include "orfield/geo/route_registration.hpp"

namespace orfield::ros1 {
namespace {

// Bounds the history (oldest half dropped): registration cost grows with it.
constexpr std::size_t kMaxSamples = 20000;

template <typename T>
void dropOldestHalf(std::vector<T>* v) {
  if (v->size() > kMaxSamples) v->erase(v->begin(), v->begin() + kMaxSamples / 2);
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

}  // namespace

GpsRoute::GpsRoute(std::vector<io::GpsSample> osm_route, const GpsRouteOptions& options)
    : osm_route_(std::move(osm_route)),
      options_(options),
      residual_m_(std::numeric_limits<double>::quiet_NaN()) {}

void GpsRoute::addFix(const Fix& fix) {
  if (!track_.empty() && fix.stamp_s <= track_.back().time_s) return;
  track_.push_back({fix.stamp_s, fix.lat_deg, fix.lon_deg, fix.alt_m});
  if (track_.size() > kMaxSamples) {
    dropOldestHalf(&track_);
    fixes_at_last_ = 0;
  }
}

void GpsRoute::addPose(double stamp_s, const core::Pose3& pose) {
  if (!stamps_.empty() && stamp_s <= stamps_.back()) return;
  const double yaw = core::toPose2(pose).yaw;
  if (!poses_.empty()) {
    travel_m_ += (pose.translation() - poses_.back().translation()).head<2>().norm();
    yaw_ += std::remainder(yaw - core::toPose2(poses_.back()).yaw, 2.0 * M_PI);
  }
  yaw_min_ = std::min(yaw_min_, yaw_);
  yaw_max_ = std::max(yaw_max_, yaw_);
  poses_.push_back(pose);
  stamps_.push_back(stamp_s);
  dropOldestHalf(&poses_);
  dropOldestHalf(&stamps_);
}

double GpsRoute::turnDeg() const { return (yaw_max_ - yaw_min_) * 180.0 / M_PI; }

core::Status GpsRoute::update() {
  const bool enough = static_cast<int>(track_.size()) >= options_.min_fixes &&
                      travel_m_ >= options_.min_travel_m && turnDeg() >= options_.min_turn_deg &&
                      poses_.size() >= 2;
  if (!route_ && !enough) {
    return core::failedPrecondition(
        "no route yet: GPS registration has " + std::to_string(track_.size()) + " of " +
        std::to_string(options_.min_fixes) + " fixes (registration_min_fixes), " + fmt(travel_m_) +
        " of " + fmt(options_.min_travel_m) + " m travelled (registration_min_travel_m) and " +
        fmt(turnDeg()) + " of " + fmt(options_.min_turn_deg) +
        " deg turned (registration_min_turn_deg)");
  }
  const bool due = !route_ || track_.size() >= fixes_at_last_ + options_.every_fixes;
  if (due) {
    const core::Status st = registerNow();
    if (!route_) return st;
  }
  return core::Status::ok();
}

core::Status GpsRoute::registerNow() {
  fixes_at_last_ = track_.size();
  // Pose times relative to the first fix: the two share the ROS clock, so the offset is ~0.
  std::vector<double> times;
  times.reserve(stamps_.size());
  for (double t : stamps_) times.push_back(t - track_.front().time_s);
  auto r = geo::registerRoute(track_, osm_route_, poses_, times);
  if (!r) {
    last_error_ = "GPS route registration (" + std::to_string(track_.size()) + " fixes, " +
                  fmt(travel_m_) + " m): " + r.status().message();
    return core::failedPrecondition(route_ ? last_error_ : "no route yet: " + last_error_);
  }
  last_error_.clear();
  residual_m_ = r->median_residual_m;
  route_ = std::make_shared<const core::Path>(std::move(r->route));
  return core::Status::ok();
}

}  // namespace orfield::ros1
