#include "orfield/sim/ego.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <random>

namespace orfield::sim {
namespace {

core::Status bad(const std::string& key, double v, const std::string& range) {
  return core::invalidArgument("ego." + key + " = " + std::to_string(v) + " is outside " + range);
}

struct Arc {
  std::size_t to;
  std::size_t road;
  bool forward;
  double length;
};

// Shortest path (Dijkstra) a -> b on the directed road graph; empty when unreachable.
std::vector<RouteLeg> shortest(const std::vector<std::vector<Arc>>& adj, std::size_t a,
                               std::size_t b, std::vector<double>* dist_out = nullptr) {
  const std::size_t n = adj.size();
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<const Arc*> via(n, nullptr);
  std::vector<std::size_t> prev(n, n);
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> q;
  dist[a] = 0;
  q.push({0, a});
  while (!q.empty()) {
    auto [d, u] = q.top();
    q.pop();
    if (d > dist[u]) continue;
    for (const Arc& e : adj[u]) {
      if (d + e.length < dist[e.to]) {
        dist[e.to] = d + e.length;
        via[e.to] = &e;
        prev[e.to] = u;
        q.push({dist[e.to], e.to});
      }
    }
  }
  if (dist_out) *dist_out = dist;
  std::vector<RouteLeg> legs;
  if (b >= n || !std::isfinite(dist[b])) return legs;
  for (std::size_t v = b; v != a; v = prev[v]) legs.push_back({via[v]->road, via[v]->forward});
  std::reverse(legs.begin(), legs.end());
  return legs;
}

core::Path smooth(const core::Path& p, int half_window) {
  core::Path out = p;
  const int n = static_cast<int>(p.size());
  for (int i = 0; i < n; ++i) {
    const int w = std::min({half_window, i, n - 1 - i});
    Eigen::Vector2d s = Eigen::Vector2d::Zero();
    for (int k = -w; k <= w; ++k) s += p.points[static_cast<std::size_t>(i + k)];
    out.points[static_cast<std::size_t>(i)] = s / (2 * w + 1);
  }
  return out;
}

// The town's roads as a directed graph (an arc per drivable direction) and the road count per
// junction.
struct DirectedRoads {
  std::vector<std::vector<Arc>> adj;
  std::vector<int> degree;
};

DirectedRoads directedRoads(const Town& town) {
  const std::size_t n = town.junctions.size();
  DirectedRoads g{std::vector<std::vector<Arc>>(n), std::vector<int>(n, 0)};
  for (std::size_t k = 0; k < town.roads.size(); ++k) {
    const TownRoad& r = town.roads[k];
    const double len = r.centreline.lengthM();
    if (r.lanes_forward > 0) g.adj[r.from].push_back({r.to, k, true, len});
    if (r.lanes_backward > 0) g.adj[r.to].push_back({r.from, k, false, len});
    ++g.degree[r.from];
    ++g.degree[r.to];
  }
  return g;
}

// Start at a random junction with >= 3 roads, go to the farthest reachable junction; with
// u_turn, by way of the first reachable dead end. Leaves route->legs empty when there is no route.
void chooseLegs(const DirectedRoads& g, const EgoParams& params, std::mt19937_64& rng,
                EgoRoute* route) {
  const std::size_t n = g.adj.size();
  std::vector<std::size_t> candidates;
  for (std::size_t i = 0; i < n; ++i)
    if (g.degree[i] >= 3) candidates.push_back(i);
  if (candidates.empty())
    for (std::size_t i = 0; i < n; ++i) candidates.push_back(i);
  const std::size_t start = candidates[rng() % candidates.size()];
  std::vector<double> dist;
  (void)shortest(g.adj, start, start, &dist);
  std::size_t goal = start;
  for (std::size_t i = 0; i < n; ++i) {
    if (std::isfinite(dist[i]) && dist[i] > dist[goal]) goal = i;
  }
  if (params.u_turn) {
    std::size_t dead = n;
    for (std::size_t i = 0; i < n; ++i)
      if (g.degree[i] == 1 && std::isfinite(dist[i])) {
        dead = i;
        break;
      }
    if (dead < n) {
      route->legs = shortest(g.adj, start, dead);
      auto back = shortest(g.adj, dead, goal);
      route->legs.insert(route->legs.end(), back.begin(), back.end());
      route->has_u_turn = true;
    }
  }
  if (route->legs.empty()) route->legs = shortest(g.adj, start, goal);
}

// A closed tour from `start`: repeatedly drive to the nearest road not yet driven (in either
// direction) and along it, until `coverage` of the roads are driven or none is reachable, then
// back to the start. A dead-end road is driven in and out (a U-turn at its end).
std::vector<RouteLeg> chooseTourLegs(const DirectedRoads& g, std::size_t road_count,
                                     std::size_t start, double coverage) {
  std::vector<bool> driven(road_count, false);
  std::size_t driven_count = 0, at = start;
  std::vector<RouteLeg> legs;
  auto drive = [&](const std::vector<RouteLeg>& part) {
    for (const RouteLeg& l : part) {
      legs.push_back(l);
      if (!driven[l.road]) driven[l.road] = true, ++driven_count;
    }
  };
  while (driven_count < coverage * static_cast<double>(road_count)) {
    std::vector<double> dist;
    (void)shortest(g.adj, at, at, &dist);
    const Arc* next = nullptr;
    std::size_t next_from = 0;
    for (std::size_t u = 0; u < g.adj.size(); ++u) {
      if (!std::isfinite(dist[u])) continue;
      for (const Arc& e : g.adj[u]) {
        if (!driven[e.road] && (!next || dist[u] < dist[next_from])) next = &e, next_from = u;
      }
    }
    if (!next) break;  // every reachable road is driven
    drive(shortest(g.adj, at, next_from));
    drive({{next->road, next->forward}});
    at = next->to;
  }
  drive(shortest(g.adj, at, start));
  return legs;
}

// The legs' centrelines joined into route->centreline, and the raw path of the right lane they
// drive (offset to the right of the centreline, rounding a dead end's turning circle at a U-turn).
core::Path traceRightLane(const Town& town, EgoRoute* route) {
  const double w = town.params.lane_width_m;
  core::Path lane;
  for (std::size_t li = 0; li < route->legs.size(); ++li) {
    const RouteLeg& leg = route->legs[li];
    const TownRoad& r = town.roads[leg.road];
    std::vector<Eigen::Vector2d> pts = r.centreline.points;
    if (!leg.forward) std::reverse(pts.begin(), pts.end());
    const int lanes_dir = leg.forward ? r.lanes_forward : r.lanes_backward;
    const bool oneway = r.lanes_backward == 0;
    const double offset = oneway ? (0.5 * lanes_dir - 0.5) * w : (lanes_dir - 0.5) * w;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      if (!route->centreline.points.empty() && i == 0) continue;
      route->centreline.points.push_back(pts[i]);
    }
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const Eigen::Vector2d t =
          (pts[std::min(i + 1, pts.size() - 1)] - pts[i > 0 ? i - 1 : 0]).normalized();
      const Eigen::Vector2d right(t.y(), -t.x());
      lane.points.push_back(pts[i] + right * offset);
    }
    // U-turn: round the dead end's turning circle (counter-clockwise, right-hand traffic).
    const bool uturn_here = li + 1 < route->legs.size() && route->legs[li + 1].road == leg.road &&
                            route->legs[li + 1].forward != leg.forward;
    if (uturn_here) {
      const Eigen::Vector2d c = pts.back();
      const Eigen::Vector2d t = (pts.back() - pts[pts.size() - 2]).normalized();
      const double a0 = std::atan2(-t.x(), t.y());  // angle of the right normal
      const double radius = 6.0;
      for (int k = 1; k < 24; ++k) {
        const double a = a0 + M_PI * k / 24.0;
        lane.points.push_back(c - t * 2.0 + radius * Eigen::Vector2d(std::cos(a), std::sin(a)));
      }
    }
  }
  return lane;
}

// Resampled every 0.5 m, three passes of a moving average over smoothing_m, resampled again.
core::Path smoothLane(core::Path lane, const EgoParams& params) {
  lane = core::resampleByArcLength(lane, 0.5);
  const int half_window = static_cast<int>(params.smoothing_m / 0.5 / 2);
  for (int pass = 0; pass < 3; ++pass) lane = smooth(lane, half_window);
  return core::resampleByArcLength(lane, 0.5);
}

// Speed per lane point: the lateral acceleration limit on the curvature, a slow start, a stop at
// the end, then the acceleration limit forwards and the deceleration limit backwards.
std::vector<double> speedProfile(const core::Path& lane, const EgoParams& params) {
  const std::size_t m = lane.size();
  std::vector<double> v(m, params.speed_max_mps);
  for (std::size_t i = 1; i + 1 < m; ++i) {
    const Eigen::Vector2d a = lane.points[i] - lane.points[i - 1],
                          b = lane.points[i + 1] - lane.points[i];
    const double turn = std::abs(std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b)));
    const double kappa = turn / std::max(1e-6, 0.5 * (a.norm() + b.norm()));
    if (kappa > 1e-6) v[i] = std::min(v[i], std::sqrt(params.lateral_accel_mps2 / kappa));
  }
  v.front() = std::min(v.front(), 0.6 * params.speed_max_mps);
  v.back() = 0.0;
  for (std::size_t i = 1; i < m; ++i) {
    const double ds = (lane.points[i] - lane.points[i - 1]).norm();
    v[i] = std::min(v[i], std::sqrt(v[i - 1] * v[i - 1] + 2 * params.accel_mps2 * ds));
  }
  for (std::size_t i = m - 1; i-- > 0;) {
    const double ds = (lane.points[i + 1] - lane.points[i]).norm();
    v[i] = std::min(v[i], std::sqrt(v[i + 1] * v[i + 1] + 2 * params.decel_mps2 * ds));
  }
  return v;
}

// Drives the lane at speed v, integrating the arc length at rate_hz: route poses, stamps, speeds.
void driveLane(const core::Path& lane, const std::vector<double>& v, const EgoParams& params,
               EgoRoute* route) {
  const std::size_t m = lane.size();
  std::vector<double> s(m, 0.0);
  for (std::size_t i = 1; i < m; ++i)
    s[i] = s[i - 1] + (lane.points[i] - lane.points[i - 1]).norm();
  const double dt = 1.0 / params.rate_hz;
  double pos = 0.0, t = 0.0;
  std::size_t seg = 0;
  while (pos < s.back() - 0.5) {
    while (seg + 2 < m && s[seg + 1] < pos) ++seg;
    const double u = std::clamp((pos - s[seg]) / std::max(1e-9, s[seg + 1] - s[seg]), 0.0, 1.0);
    const Eigen::Vector2d p = (1 - u) * lane.points[seg] + u * lane.points[seg + 1];
    const std::size_t ahead = std::min(seg + 2, m - 1), behind = seg > 0 ? seg - 1 : 0;
    const Eigen::Vector2d dir = lane.points[ahead] - lane.points[behind];
    route->poses.push_back({p.x(), p.y(), std::atan2(dir.y(), dir.x())});
    route->stamps_s.push_back(t);
    const double speed = std::max(0.5, (1 - u) * v[seg] + u * v[seg + 1]);
    route->speeds_mps.push_back(speed);
    pos += speed * dt;
    t += dt;
  }
}

// Odometry: integrate the exact increments with a scale error and a yaw drift per metre.
std::vector<core::Pose2> driftedOdometry(const std::vector<core::Pose2>& poses,
                                         const EgoParams& params) {
  std::vector<core::Pose2> odometry = poses;
  if (params.odometry_drift_percent == 0.0 && params.odometry_yaw_drift_deg_per_100m == 0.0)
    return odometry;
  core::Pose2 acc = poses.front();
  for (std::size_t i = 1; i < poses.size(); ++i) {
    core::Pose2 inc = poses[i - 1].inverse() * poses[i];
    const double len = std::hypot(inc.x, inc.y);
    inc.x *= 1.0 + params.odometry_drift_percent / 100.0;
    inc.y *= 1.0 + params.odometry_drift_percent / 100.0;
    inc.yaw += params.odometry_yaw_drift_deg_per_100m * M_PI / 180.0 * len / 100.0;
    acc = acc * inc;
    odometry[i] = acc;
  }
  return odometry;
}
}  // namespace

core::Status EgoParams::validate() const {
  if (!(speed_max_mps > 0.5 && speed_max_mps <= 40))
    return bad("speed_max_mps", speed_max_mps, "(0.5, 40]");
  if (!(lateral_accel_mps2 > 0.2 && lateral_accel_mps2 <= 6))
    return bad("lateral_accel_mps2", lateral_accel_mps2, "(0.2, 6]");
  if (!(accel_mps2 > 0.1 && accel_mps2 <= 5)) return bad("accel_mps2", accel_mps2, "(0.1, 5]");
  if (!(decel_mps2 > 0.1 && decel_mps2 <= 8)) return bad("decel_mps2", decel_mps2, "(0.1, 8]");
  if (!(smoothing_m >= 0 && smoothing_m <= 30)) return bad("smoothing_m", smoothing_m, "[0, 30]");
  if (!(rate_hz >= 1 && rate_hz <= 100)) return bad("rate_hz", rate_hz, "[1, 100]");
  if (!(std::abs(odometry_drift_percent) <= 10))
    return bad("odometry_drift_percent", odometry_drift_percent, "[-10, 10]");
  if (!(std::abs(odometry_yaw_drift_deg_per_100m) <= 20))
    return bad("odometry_yaw_drift_deg_per_100m", odometry_yaw_drift_deg_per_100m, "[-20, 20]");
  return core::Status::ok();
}

core::Expected<EgoParams> egoParamsFromYaml(const YAML::Node& node, const std::string& origin) {
  EgoParams p;
  if (!node) return p;
  if (!node.IsMap()) return core::invalidArgument(origin + ": ego must be a map");
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    try {
      if (key == "speed_max_mps")
        p.speed_max_mps = kv.second.as<double>();
      else if (key == "lateral_accel_mps2")
        p.lateral_accel_mps2 = kv.second.as<double>();
      else if (key == "accel_mps2")
        p.accel_mps2 = kv.second.as<double>();
      else if (key == "decel_mps2")
        p.decel_mps2 = kv.second.as<double>();
      else if (key == "smoothing_m")
        p.smoothing_m = kv.second.as<double>();
      else if (key == "u_turn")
        p.u_turn = kv.second.as<bool>();
      else if (key == "rate_hz")
        p.rate_hz = kv.second.as<double>();
      else if (key == "odometry_drift_percent")
        p.odometry_drift_percent = kv.second.as<double>();
      else if (key == "odometry_yaw_drift_deg_per_100m")
        p.odometry_yaw_drift_deg_per_100m = kv.second.as<double>();
      else
        return core::invalidArgument(origin + ": unknown key ego." + key);
    } catch (const YAML::Exception&) {
      return core::invalidArgument(origin + ": ego." + key + " has the wrong type");
    }
  }
  ORFIELD_RETURN_IF_ERROR(p.validate().withContext(origin));
  return p;
}

core::Expected<EgoRoute> planEgoRoute(const Town& town, const EgoParams& params,
                                      std::uint64_t seed) {
  ORFIELD_RETURN_IF_ERROR(params.validate());
  if (town.roads.empty()) return core::invalidArgument("planEgoRoute: the town has no roads");
  std::mt19937_64 rng(seed ^ 0x9E3779B97F4A7C15ull);
  EgoRoute route;
  chooseLegs(directedRoads(town), params, rng, &route);
  if (route.legs.empty())
    return core::failedPrecondition("planEgoRoute: no route from the start junction");
  route.lane_path = smoothLane(traceRightLane(town, &route), params);
  const core::Path& lane = route.lane_path;
  if (lane.size() < 4)
    return core::failedPrecondition("planEgoRoute: the route is shorter than 2 m");
  driveLane(lane, speedProfile(lane, params), params, &route);
  route.odometry = driftedOdometry(route.poses, params);
  return route;
}

core::Expected<EgoRoute> planTourRoute(const Town& town, const EgoParams& params,
                                       std::uint64_t seed, int start, int starts, double coverage) {
  ORFIELD_RETURN_IF_ERROR(params.validate());
  if (town.roads.empty()) return core::invalidArgument("planTourRoute: the town has no roads");
  if (starts < 1 || start < 0 || start >= starts)
    return core::invalidArgument("planTourRoute: start " + std::to_string(start) + " of " +
                                 std::to_string(starts) + ": need 0 <= start < starts");
  if (!(coverage > 0.0 && coverage <= 1.0))
    return core::invalidArgument("planTourRoute: coverage must be in (0, 1]");
  const DirectedRoads g = directedRoads(town);
  std::mt19937_64 rng(seed ^ 0x9E3779B97F4A7C15ull);
  std::vector<std::size_t> candidates;
  for (std::size_t i = 0; i < g.adj.size(); ++i)
    if (g.degree[i] >= 3) candidates.push_back(i);
  if (candidates.empty()) return core::failedPrecondition("planTourRoute: no junction");
  EgoRoute route;
  route.legs =
      chooseTourLegs(g, town.roads.size(), candidates[rng() % candidates.size()], coverage);
  if (route.legs.size() < 2) return core::failedPrecondition("planTourRoute: no tour");
  // Start k of n: the same closed tour, begun k/n of its legs later.
  const std::size_t offset =
      route.legs.size() * static_cast<std::size_t>(start) / static_cast<std::size_t>(starts);
  std::rotate(route.legs.begin(), route.legs.begin() + static_cast<long>(offset), route.legs.end());
  for (std::size_t i = 0; i + 1 < route.legs.size(); ++i) {
    const RouteLeg &a = route.legs[i], &b = route.legs[i + 1];
    route.has_u_turn = route.has_u_turn || (a.road == b.road && a.forward != b.forward);
  }
  route.lane_path = smoothLane(traceRightLane(town, &route), params);
  if (route.lane_path.size() < 4)
    return core::failedPrecondition("planTourRoute: the tour is shorter than 2 m");
  driveLane(route.lane_path, speedProfile(route.lane_path, params), params, &route);
  route.odometry = driftedOdometry(route.poses, params);
  return route;
}

core::Pose3 sensorPose(const Town& town, const core::Pose2& vehicle, double mount_height_m) {
  const double h = 1.0;
  const Eigen::Vector2d f = vehicle.heading(), l(-f.y(), f.x());
  const Eigen::Vector2d p = vehicle.translation();
  const double z = town.groundZ(p.x(), p.y());
  const double slope_f = (town.groundZ(p.x() + h * f.x(), p.y() + h * f.y()) -
                          town.groundZ(p.x() - h * f.x(), p.y() - h * f.y())) /
                         (2 * h);
  const double slope_l = (town.groundZ(p.x() + h * l.x(), p.y() + h * l.y()) -
                          town.groundZ(p.x() - h * l.x(), p.y() - h * l.y())) /
                         (2 * h);
  core::Pose3 pose = core::Pose3::Identity();
  pose.linear() = (Eigen::AngleAxisd(vehicle.yaw, Eigen::Vector3d::UnitZ()) *
                   Eigen::AngleAxisd(-std::atan(slope_f), Eigen::Vector3d::UnitY()) *
                   Eigen::AngleAxisd(std::atan(slope_l), Eigen::Vector3d::UnitX()))
                      .toRotationMatrix();
  pose.translation() =
      Eigen::Vector3d(p.x(), p.y(), z) + pose.linear() * Eigen::Vector3d(0, 0, mount_height_m);
  return pose;
}

}  // namespace orfield::sim
