#include "orfield/observe/route_fit.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <vector>

namespace orfield::observe {
namespace {

struct Nearest {
  double distance = std::numeric_limits<double>::infinity();
  Eigen::Vector2d direction = Eigen::Vector2d::Zero();  // unit, of the nearest segment
};

Nearest nearestSegment(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& r) {
  Nearest best;
  if (r.size() == 1) best.distance = (p - r.front()).norm();
  for (std::size_t i = 0; i + 1 < r.size(); ++i) {
    const Eigen::Vector2d ab = r[i + 1] - r[i];
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - r[i]).dot(ab) / len2, 0.0, 1.0) : 0.0;
    const double d = (p - (r[i] + t * ab)).norm();
    if (d < best.distance) {
      best.distance = d;
      if (len2 > 0.0) best.direction = ab / std::sqrt(len2);
    }
  }
  return best;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

}  // namespace

RouteFit assessRouteFit(const core::Path& trajectory, const core::Path& route,
                        std::size_t max_samples) {
  RouteFit fit;
  const auto& t = trajectory.points;
  if (t.empty() || route.points.empty() || max_samples == 0) return fit;
  fit.driven_m = trajectory.lengthM();
  const std::size_t n = std::min(max_samples, t.size());
  std::vector<double> distances;
  double dot_sum = 0.0, weight = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = n == 1 ? 0 : k * (t.size() - 1) / (n - 1);
    const Nearest near = nearestSegment(t[i], route.points);
    distances.push_back(near.distance);
    fit.max_distance_m = std::max(fit.max_distance_m, near.distance);
    // The driving direction over the stretch to the next sample.
    const std::size_t j = k + 1 < n ? (k + 1) * (t.size() - 1) / (n - 1) : i;
    const Eigen::Vector2d step = t[j] - t[i];
    const double len = step.norm();
    if (len > 0.0 && near.direction.squaredNorm() > 0.0) {
      dot_sum += step.dot(near.direction);
      weight += len;
    }
  }
  fit.samples = n;
  fit.median_distance_m = median(std::move(distances));
  if (weight > 0.0) fit.direction_cos = dot_sum / weight;
  return fit;
}

core::Status checkRouteDistance(const RouteFit& fit, const std::string& what) {
  if (fit.samples == 0 || fit.median_distance_m <= kMaxMedianRouteDistance_m) {
    return core::Status::ok();
  }
  char buf[256];
  std::snprintf(buf, sizeof buf,
                ": the route lies a median %.1f m (max %.1f m) from the trajectory over %zu poses, "
                "more than %.0f m: it does not belong to this trajectory (wrong file, frame or "
                "registration?)",
                fit.median_distance_m, fit.max_distance_m, fit.samples, kMaxMedianRouteDistance_m);
  return core::invalidArgument(what + buf);
}

std::optional<std::string> routeDirectionWarning(const RouteFit& fit, const std::string& what) {
  if (fit.samples == 0 || fit.driven_m < 5.0 || fit.direction_cos >= kReversedRouteCos) {
    return std::nullopt;
  }
  char buf[256];
  std::snprintf(buf, sizeof buf,
                ": the route runs against the driving direction (mean cosine %.2f over %.0f m "
                "driven, below %.1f): a reversed route?",
                fit.direction_cos, fit.driven_m, kReversedRouteCos);
  return what + buf;
}

}  // namespace orfield::observe
