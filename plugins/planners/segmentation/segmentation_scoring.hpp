// The segmentation baseline's waypoint scoring (Se., Gao et al. 2024; method-reference §5.4 row
// Se.), free of any grid so that a test can check it against hand-computed numbers: four raw
// terms per frontier waypoint (metres and radians, ego frame), each min-max normalised over the
// candidates to a goodness in [0, 1] (1 = best), weighted and summed; the highest sum wins. The
// temporal window (past choices, map frame, with their time) lives in the runner's per-pair
// PlanRequest::state slot; README.md defines every term.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <deque>
#include <vector>

#include "orfield/core/pose.hpp"

namespace orfield_segmentation {

struct Weights {
  double osm = 1.2;       // OSM proximity
  double distance = 0.7;  // distance from the start
  double angle = 1.4;     // bearing agreement with the OSM goal
  double change = 1.0;    // agreement with the recent choices
};

// One waypoint chosen on an earlier frame: its time and its position in the map frame.
struct PastChoice {
  double stamp_s = 0.0;
  Eigen::Vector2d goal_map = Eigen::Vector2d::Zero();
};

// What the planner keeps in PlanRequest::state: its choices, oldest first.
struct History {
  std::deque<PastChoice> choices;
};

// The past choices with age in (0, window_s] at `now_s`, expressed in the current ego frame
// (ego_in_map = the ego pose in the map frame). A choice of the same or a later time is no
// history (a replanned or a restarted frame).
inline std::vector<Eigen::Vector2d> recentChoicesInEgo(const History& history,
                                                       const orfield::core::Pose2& ego_in_map,
                                                       double now_s, double window_s) {
  const orfield::core::Pose2 map_to_ego = ego_in_map.inverse();
  std::vector<Eigen::Vector2d> out;
  for (const PastChoice& c : history.choices) {
    const double age = now_s - c.stamp_s;
    if (age > 0.0 && age <= window_s + 1e-9) out.push_back(map_to_ego.transform(c.goal_map));
  }
  return out;
}

// Adds this frame's choice (ego frame) and drops what can no longer enter any window.
inline void rememberChoice(History* history, const orfield::core::Pose2& ego_in_map, double now_s,
                           double window_s, const Eigen::Vector2d& goal_ego) {
  auto& q = history->choices;
  q.erase(std::remove_if(q.begin(), q.end(),
                         [&](const PastChoice& c) {
                           return now_s - c.stamp_s > window_s + 1e-9 || c.stamp_s >= now_s;
                         }),
          q.end());
  q.push_back({now_s, ego_in_map.transform(goal_ego)});
}

// Raw terms of one waypoint. Lower is better for osm_m, angle_rad and change_m; higher is better
// for distance_m. change_m is 0 when there is no history.
struct RawTerms {
  double osm_m = 0.0;       // |w - g|, g = the OSM goal (last route window point)
  double distance_m = 0.0;  // |w - s|, s = the start
  double angle_rad = 0.0;   // |bearing(w - s) - bearing(g - s)|, in [0, pi]
  double change_m = 0.0;    // mean |w - h| over the recent choices h (ego frame)
};

struct ScoredWaypoint {
  Eigen::Vector2d point = Eigen::Vector2d::Zero();
  RawTerms raw;
  RawTerms goodness;  // each term min-max normalised to [0, 1], 1 = best
  double score = 0.0;
};

inline RawTerms rawTerms(const Eigen::Vector2d& w, const Eigen::Vector2d& start,
                         const Eigen::Vector2d& osm_goal,
                         const std::vector<Eigen::Vector2d>& recent) {
  RawTerms t;
  t.osm_m = (w - osm_goal).norm();
  t.distance_m = (w - start).norm();
  const Eigen::Vector2d a = w - start, b = osm_goal - start;
  if (a.norm() > 1e-9 && b.norm() > 1e-9) {
    t.angle_rad = std::abs(std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b)));
  }
  for (const Eigen::Vector2d& h : recent) t.change_m += (w - h).norm();
  if (!recent.empty()) t.change_m /= static_cast<double>(recent.size());
  return t;
}

// Min-max goodness of values[i]: (max - v) / (max - min) when lower is better, (v - min) /
// (max - min) when higher is better; 0 for every candidate when all values are equal (the term
// does not discriminate).
inline std::vector<double> minMaxGoodness(const std::vector<double>& values, bool higher_better) {
  std::vector<double> out(values.size(), 0.0);
  if (values.empty()) return out;
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  const double range = *hi - *lo;
  if (!(range > 1e-12)) return out;
  for (std::size_t i = 0; i < values.size(); ++i) {
    out[i] = higher_better ? (values[i] - *lo) / range : (*hi - values[i]) / range;
  }
  return out;
}

// Scores every candidate; returns them in input order.
inline std::vector<ScoredWaypoint> scoreWaypoints(const std::vector<Eigen::Vector2d>& candidates,
                                                  const Eigen::Vector2d& start,
                                                  const Eigen::Vector2d& osm_goal,
                                                  const std::vector<Eigen::Vector2d>& recent,
                                                  const Weights& weights) {
  const std::size_t n = candidates.size();
  std::vector<ScoredWaypoint> out(n);
  std::vector<double> osm(n), dist(n), angle(n), change(n);
  for (std::size_t i = 0; i < n; ++i) {
    out[i].point = candidates[i];
    out[i].raw = rawTerms(candidates[i], start, osm_goal, recent);
    osm[i] = out[i].raw.osm_m;
    dist[i] = out[i].raw.distance_m;
    angle[i] = out[i].raw.angle_rad;
    change[i] = out[i].raw.change_m;
  }
  const std::vector<double> g_osm = minMaxGoodness(osm, false);
  const std::vector<double> g_dist = minMaxGoodness(dist, true);
  const std::vector<double> g_angle = minMaxGoodness(angle, false);
  const std::vector<double> g_change =
      recent.empty() ? std::vector<double>(n, 0.0) : minMaxGoodness(change, false);
  for (std::size_t i = 0; i < n; ++i) {
    out[i].goodness = {g_osm[i], g_dist[i], g_angle[i], g_change[i]};
    out[i].score = weights.osm * g_osm[i] + weights.distance * g_dist[i] +
                   weights.angle * g_angle[i] + weights.change * g_change[i];
  }
  return out;
}

// Index of the best scored waypoint (the first of equals); -1 for none.
inline int bestWaypoint(const std::vector<ScoredWaypoint>& scored) {
  int best = -1;
  for (std::size_t i = 0; i < scored.size(); ++i) {
    if (best < 0 || scored[i].score > scored[static_cast<std::size_t>(best)].score) {
      best = static_cast<int>(i);
    }
  }
  return best;
}

}  // namespace orfield_segmentation
