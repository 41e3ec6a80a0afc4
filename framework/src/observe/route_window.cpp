#include "orfield/observe/route_window.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace orfield::observe {

core::Status RouteWindowParams::validate() const {
  auto bad = [](const char* name, double v, const char* range) {
    return core::invalidArgument(std::string("route.") + name + " = " + std::to_string(v) +
                                 " must be " + range);
  };
  if (!(swath_m > 0.0 && swath_m <= 1000.0)) return bad("swath_m", swath_m, "in (0, 1000] m");
  if (!(rdp_epsilon_m > 0.0 && rdp_epsilon_m <= 100.0)) {
    return bad("rdp_epsilon_m", rdp_epsilon_m, "in (0, 100] m");
  }
  if (!(uturn_cos >= -1.0 && uturn_cos <= 1.0)) return bad("uturn_cos", uturn_cos, "in [-1, 1]");
  if (!(heading_gate_deg > 0.0 && heading_gate_deg <= 180.0)) {
    return bad("heading_gate_deg", heading_gate_deg, "in (0, 180]");
  }
  if (!(max_advance_m > 0.0)) return bad("max_advance_m", max_advance_m, "> 0");
  if (!(max_offset_m > 0.0)) return bad("max_offset_m", max_offset_m, "> 0");
  return core::Status::ok();
}

namespace {

double pointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                            const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 <= 0.0) return (p - a).norm();
  const double t = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

// Unit direction of the route at index i (towards the next point, the previous one at the end).
Eigen::Vector2d routeDirection(const std::vector<Eigen::Vector2d>& r, std::size_t i) {
  Eigen::Vector2d d = Eigen::Vector2d::Zero();
  for (std::size_t k = i + 1; k < r.size() && d.squaredNorm() < 1e-12; ++k) d = r[k] - r[i];
  for (std::size_t k = i; k > 0 && d.squaredNorm() < 1e-12; --k) d = r[i] - r[k - 1];
  const double n = d.norm();
  return n > 0.0 ? Eigen::Vector2d(d / n) : Eigen::Vector2d(1.0, 0.0);
}

}  // namespace

std::vector<std::size_t> rdpIndices(const std::vector<Eigen::Vector2d>& points, double epsilon) {
  std::vector<std::size_t> keep;
  if (points.empty()) return keep;
  if (points.size() == 1) return {0};
  std::vector<char> kept(points.size(), 0);
  kept.front() = kept.back() = 1;
  std::vector<std::pair<std::size_t, std::size_t>> stack{{0, points.size() - 1}};
  while (!stack.empty()) {
    const auto [a, b] = stack.back();
    stack.pop_back();
    double worst = -1.0;
    std::size_t worst_i = a;
    for (std::size_t i = a + 1; i < b; ++i) {
      const double d = pointSegmentDistance(points[i], points[a], points[b]);
      if (d > worst) worst = d, worst_i = i;
    }
    if (worst > epsilon) {
      kept[worst_i] = 1;
      stack.push_back({a, worst_i});
      stack.push_back({worst_i, b});
    }
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (kept[i]) keep.push_back(i);
  }
  return keep;
}

std::optional<std::size_t> CausalRouteLocaliser::update(const core::Path& route_map,
                                                        const core::Pose2& ego) {
  const auto& r = route_map.points;
  if (r.empty()) return std::nullopt;
  const std::size_t begin = last_ ? std::min(*last_, r.size() - 1) : 0;
  const double cos_gate = std::cos(params_.heading_gate_deg * M_PI / 180.0);
  const Eigen::Vector2d p = ego.translation(), h = ego.heading();
  double best = std::numeric_limits<double>::infinity();
  std::optional<std::size_t> best_i;
  double advanced = 0.0;
  for (std::size_t i = begin; i < r.size(); ++i) {
    if (i > begin) advanced += (r[i] - r[i - 1]).norm();
    // The first localisation searches the whole route; later ones only a stretch ahead.
    if ((last_ || params_.first_match_at_start) && advanced > params_.max_advance_m) break;
    const double d = (r[i] - p).norm();
    if (d >= best || d > params_.max_offset_m) continue;
    if (routeDirection(r, i).dot(h) < cos_gate) continue;
    best = d;
    best_i = i;
  }
  if (best_i) last_ = best_i;
  return best_i;
}

// dtwAlign: dtw.cpp (memory-bounded).

core::Expected<RouteWindow> extractRouteWindow(const core::Path& route_map, std::size_t matched,
                                               const core::Pose2& ego_in_map,
                                               const RouteWindowParams& params) {
  const auto& r = route_map.points;
  if (r.empty()) return core::invalidArgument("route window: the route is empty");
  if (matched >= r.size()) {
    return core::Status(core::StatusCode::kOutOfRange,
                        "route window: matched index " + std::to_string(matched) +
                            " is outside the route of " + std::to_string(r.size()) + " points");
  }
  const Eigen::Vector2d centre = r[matched];
  std::size_t lo = matched, hi = matched;
  while (lo > 0 && (r[lo - 1] - centre).norm() <= params.swath_m) --lo;
  while (hi + 1 < r.size() && (r[hi + 1] - centre).norm() <= params.swath_m) ++hi;

  // U-turns: RDP vertices of the window where the route folds back on itself.
  const std::vector<Eigen::Vector2d> window(r.begin() + lo, r.begin() + hi + 1);
  const std::vector<std::size_t> keep = rdpIndices(window, params.rdp_epsilon_m);
  const std::size_t m = matched - lo;
  std::size_t cut_lo = 0, cut_hi = window.size() - 1;
  for (std::size_t k = 1; k + 1 < keep.size(); ++k) {
    const Eigen::Vector2d a = window[keep[k]] - window[keep[k - 1]];
    const Eigen::Vector2d b = window[keep[k + 1]] - window[keep[k]];
    const double na = a.norm(), nb = b.norm();
    if (na <= 0.0 || nb <= 0.0 || a.dot(b) / (na * nb) >= params.uturn_cos) continue;
    const std::size_t v = keep[k];
    if (v > m && v < cut_hi) cut_hi = v;
    if (v < m && v > cut_lo) cut_lo = v;
  }
  RouteWindow out;
  const core::Pose2 to_ego = ego_in_map.inverse();
  for (std::size_t i = cut_lo; i <= cut_hi; ++i)
    out.points.points.push_back(to_ego.transform(window[i]));
  out.matched = m - cut_lo;
  out.route_begin = lo + cut_lo;
  return out;
}

}  // namespace orfield::observe
