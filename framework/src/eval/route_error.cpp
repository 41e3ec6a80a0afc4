#include "orfield/eval/route_error.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

namespace orfield::eval {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Match {
  double s = 0.0, distance = std::numeric_limits<double>::infinity(), lateral = 0.0, yaw = 0.0;
  bool found = false;
};

class RouteGeometry {
 public:
  explicit RouteGeometry(const core::Path& route) : pts_(route.points) {
    s_.resize(pts_.size(), 0.0);
    for (std::size_t i = 1; i < pts_.size(); ++i)
      s_[i] = s_[i - 1] + (pts_[i] - pts_[i - 1]).norm();
  }
  double length() const { return s_.back(); }

  // Nearest point on the segments overlapping [s_lo, s_hi] whose direction passes the gate.
  Match project(const core::Pose2& pose, double s_lo, double s_hi, double gate_cos) const {
    Match best;
    const Eigen::Vector2d p(pose.x, pose.y), h = pose.heading();
    for (std::size_t i = 0; i + 1 < pts_.size(); ++i) {
      if (s_[i + 1] < s_lo || s_[i] > s_hi) continue;
      const Eigen::Vector2d a = pts_[i], d = pts_[i + 1] - a;
      const double len = d.norm();
      if (len < 1e-9) continue;
      const Eigen::Vector2d u = d / len;
      if (u.dot(h) < gate_cos) continue;
      const double t = std::clamp((p - a).dot(u), 0.0, len);
      const Eigen::Vector2d q = a + t * u, v = q - p;
      const double dist = v.norm();
      if (dist < best.distance) {
        best.found = true;
        best.distance = dist;
        best.s = s_[i] + t;
        best.lateral = h.x() * v.y() - h.y() * v.x();
        best.yaw = std::atan2(u.y(), u.x());
      }
    }
    return best;
  }

  // The point at arc length s (nullopt past either end).
  std::optional<Eigen::Vector2d> at(double s) const {
    if (s < 0.0 || s > s_.back()) return std::nullopt;
    const auto it = std::upper_bound(s_.begin(), s_.end(), s);
    const std::size_t i = std::min<std::size_t>(
        pts_.size() - 2,
        static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, std::distance(s_.begin(), it) - 1)));
    const double len = s_[i + 1] - s_[i];
    const double t = len > 1e-12 ? (s - s_[i]) / len : 0.0;
    return pts_[i] + std::clamp(t, 0.0, 1.0) * (pts_[i + 1] - pts_[i]);
  }

 private:
  std::vector<Eigen::Vector2d> pts_;
  std::vector<double> s_;
};

double pointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                            const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  const double l2 = d.squaredNorm();
  const double t = l2 > 1e-18 ? std::clamp((p - a).dot(d) / l2, 0.0, 1.0) : 0.0;
  return (a + t * d - p).norm();
}

nlohmann::json statsJson(const RouteErrorStats& s) {
  return {{"n", s.n}, {"mean", s.mean}, {"median", s.median}, {"p90", s.p90}, {"max", s.max}};
}

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nullptr; }

}  // namespace

core::Status RouteErrorParams::validate() const {
  auto positive = [](const char* name, double v, double hi) {
    if (std::isfinite(v) && v > 0.0 && v <= hi) return core::Status::ok();
    std::ostringstream os;
    os << "route_error." << name << " = " << v << " is outside (0, " << hi << "]";
    return core::invalidArgument(os.str());
  };
  ORFIELD_RETURN_IF_ERROR(positive("lookahead_m", lookahead_m, 500.0));
  ORFIELD_RETURN_IF_ERROR(positive("gap_m", gap_m, 1000.0));
  ORFIELD_RETURN_IF_ERROR(positive("heading_gate_deg", heading_gate_deg, 180.0));
  ORFIELD_RETURN_IF_ERROR(positive("search_back_m", search_back_m, 10000.0));
  ORFIELD_RETURN_IF_ERROR(positive("search_ahead_m", search_ahead_m, 10000.0));
  return core::Status::ok();
}

RouteErrorStats routeErrorStats(std::vector<double> values) {
  values.erase(
      std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }),
      values.end());
  RouteErrorStats s;
  s.n = values.size();
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  double sum = 0.0;
  for (double v : values) sum += v;
  s.mean = sum / static_cast<double>(s.n);
  const std::size_t mid = s.n / 2;
  s.median = s.n % 2 ? values[mid] : 0.5 * (values[mid - 1] + values[mid]);
  const auto rank = static_cast<std::size_t>(std::ceil(0.9 * static_cast<double>(s.n)));
  s.p90 = values[std::max<std::size_t>(rank, 1) - 1];
  s.max = values.back();
  return s;
}

core::Expected<RouteErrorReport> measureRouteError(const std::vector<core::Pose2>& poses,
                                                   const core::Path& route,
                                                   const RouteErrorParams& params) {
  ORFIELD_RETURN_IF_ERROR(params.validate());
  if (poses.empty()) return core::invalidArgument("route error: no poses");
  if (route.size() < 2) return core::invalidArgument("route error: the route has < 2 points");
  const RouteGeometry geom(route);
  const double gate_cos = std::cos(params.heading_gate_deg * M_PI / 180.0);
  const double inf = std::numeric_limits<double>::infinity();

  RouteErrorReport report;
  report.route_length_m = geom.length();
  std::vector<double> traj_s(poses.size(), 0.0);
  for (std::size_t i = 1; i < poses.size(); ++i) {
    traj_s[i] =
        traj_s[i - 1] + std::hypot(poses[i].x - poses[i - 1].x, poses[i].y - poses[i - 1].y);
  }
  report.trajectory_length_m = traj_s.back();

  std::optional<double> last_s;
  report.frames.resize(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    Match m;
    if (last_s) {
      m = geom.project(poses[i], *last_s - params.search_back_m, *last_s + params.search_ahead_m,
                       gate_cos);
    }
    if (!m.found || m.distance > params.gap_m) {  // first frame, or lost: search everywhere
      const Match global = geom.project(poses[i], -inf, inf, gate_cos);
      if (global.found && global.distance < m.distance) m = global;
    }
    if (!m.found) m = geom.project(poses[i], -inf, inf, -1.0);  // no segment passes the gate
    RouteErrorFrame& f = report.frames[i];
    f.frame = i;
    f.route_s_m = m.s;
    f.distance_m = m.distance;
    f.lateral_m = m.lateral;
    f.heading_deg = core::wrapAngle(m.yaw - poses[i].yaw) * 180.0 / M_PI;
    f.gap = m.distance > params.gap_m;
    if (!f.gap) last_s = m.s;
  }

  // Local target against the driven future, and the drift of the lateral offset.
  for (std::size_t i = 0; i < poses.size(); ++i) {
    RouteErrorFrame& f = report.frames[i];
    f.target_offset_m = kNaN;
    f.drift_m = kNaN;
    if (f.gap) continue;
    std::size_t j = i;
    while (j < poses.size() && traj_s[j] - traj_s[i] < params.lookahead_m) ++j;
    if (j >= poses.size()) continue;  // the drive ends before the lookahead
    if (!report.frames[j].gap) f.drift_m = std::abs(report.frames[j].lateral_m - f.lateral_m);
    const auto target = geom.at(f.route_s_m + params.lookahead_m);
    if (!target) continue;
    double best = inf;
    for (std::size_t k = i; k + 1 < poses.size(); ++k) {
      if (traj_s[k] - traj_s[i] > 3.0 * params.lookahead_m) break;
      best = std::min(best, pointSegmentDistance(*target, {poses[k].x, poses[k].y},
                                                 {poses[k + 1].x, poses[k + 1].y}));
    }
    f.target_offset_m = best;
  }

  std::vector<double> abs_lat, lat, head, target, drift;
  bool in_gap = false;
  double gap_start = 0.0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const RouteErrorFrame& f = report.frames[i];
    if (f.gap) {
      ++report.gap_frames;
      if (!in_gap) ++report.gap_runs, gap_start = traj_s[i];
      in_gap = true;
      report.longest_gap_m = std::max(report.longest_gap_m, traj_s[i] - gap_start);
      continue;
    }
    in_gap = false;
    abs_lat.push_back(std::abs(f.lateral_m));
    lat.push_back(f.lateral_m);
    head.push_back(std::abs(f.heading_deg));
    target.push_back(f.target_offset_m);
    drift.push_back(f.drift_m);
  }
  report.abs_lateral_m = routeErrorStats(abs_lat);
  report.signed_lateral_m = routeErrorStats(lat);
  report.abs_heading_deg = routeErrorStats(head);
  report.target_offset_m = routeErrorStats(target);
  report.drift_m = routeErrorStats(drift);
  report.gap_fraction = static_cast<double>(report.gap_frames) / static_cast<double>(poses.size());
  return report;
}

std::string formatRouteErrorTable(const RouteErrorReport& r, const std::string& title) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(2);
  os << "# route error: " << title << "\n\n"
     << r.frames.size() << " frames, trajectory " << r.trajectory_length_m << " m, route "
     << r.route_length_m << " m; route gaps: " << r.gap_frames << " frames ("
     << 100.0 * r.gap_fraction << " %) in " << r.gap_runs << " runs, longest " << r.longest_gap_m
     << " m\n\n"
     << "| quantity | n | mean | median | p90 | max |\n|---|---|---|---|---|---|\n";
  auto row = [&](const char* name, const RouteErrorStats& s) {
    os << "| " << name << " | " << s.n << " | " << s.mean << " | " << s.median << " | " << s.p90
       << " | " << s.max << " |\n";
  };
  row("lateral offset |m|", r.abs_lateral_m);
  row("lateral offset, signed (left +) [m]", r.signed_lateral_m);
  row("heading error |deg|", r.abs_heading_deg);
  row("local target to driven path [m]", r.target_offset_m);
  row("lateral drift over the lookahead [m]", r.drift_m);
  return os.str();
}

std::string formatRouteErrorJson(const RouteErrorReport& r, bool per_frame) {
  nlohmann::json j = {{"frames", r.frames.size()},
                      {"trajectory_length_m", r.trajectory_length_m},
                      {"route_length_m", r.route_length_m},
                      {"gap_frames", r.gap_frames},
                      {"gap_runs", r.gap_runs},
                      {"gap_fraction", r.gap_fraction},
                      {"longest_gap_m", r.longest_gap_m},
                      {"abs_lateral_m", statsJson(r.abs_lateral_m)},
                      {"signed_lateral_m", statsJson(r.signed_lateral_m)},
                      {"abs_heading_deg", statsJson(r.abs_heading_deg)},
                      {"target_offset_m", statsJson(r.target_offset_m)},
                      {"drift_m", statsJson(r.drift_m)}};
  if (per_frame) {
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& f : r.frames) {
      rows.push_back({{"frame", f.frame},
                      {"route_s_m", f.route_s_m},
                      {"distance_m", f.distance_m},
                      {"lateral_m", f.lateral_m},
                      {"heading_deg", f.heading_deg},
                      {"target_offset_m", number(f.target_offset_m)},
                      {"drift_m", number(f.drift_m)},
                      {"gap", f.gap}});
    }
    j["per_frame"] = std::move(rows);
  }
  return j.dump(2) + "\n";
}

}  // namespace orfield::eval
