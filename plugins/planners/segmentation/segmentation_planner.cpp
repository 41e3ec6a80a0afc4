// segmentation: the paper's segmentation-based baseline Se. (Gao et al. 2024, the authors'
// `skeleton_scoring`; method-reference §5.4 row Se.). Field-free: frontier waypoints of the
// observation's free space (§3.1 frontiers, orfield::observe::frontierClusters) are scored by OSM
// proximity, distance, angle and change over a 2.1 s window (segmentation_scoring.hpp), the best
// one (or the OSM goal when none is within 40 m of it) is the goal, and the best of 100 random
// quadratic Beziers to it by traversable fraction + 1 / length is the path. README.md defines it.
#include <any>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "orfield/observe/training_labels.hpp"
#include "orfield/plugin/register.hpp"
#include "segmentation_scoring.hpp"

namespace orfield_segmentation {

using orfield::core::Status;
using orfield::plugin::PlanStatus;

struct Params {
  Weights weights;
  double window_s = 2.1;
  double fallback_distance_m = 40.0;
  int curves = 100;
  double control_range_m = 16.0;
  int segments = 100;
  int border_cells = 8;
  int major_blind_cells = 160;
  int min_frontier_cells = 40;
  bool record_candidates = true;

  Status validate() const {
    for (double w : {weights.osm, weights.distance, weights.angle, weights.change}) {
      if (!(w >= 0.0) || !std::isfinite(w)) {
        return orfield::core::invalidArgument("weight_* = " + std::to_string(w) +
                                              " must be finite and >= 0");
      }
    }
    if (!(window_s >= 0.0) || !std::isfinite(window_s)) {
      return orfield::core::invalidArgument("window_s = " + std::to_string(window_s) +
                                            " must be finite and >= 0");
    }
    if (!(fallback_distance_m > 0.0) || !(control_range_m >= 0.0)) {
      return orfield::core::invalidArgument(
          "fallback_distance_m must be > 0 and control_range_m >= 0");
    }
    if (curves < 1 || segments < 1) {
      return orfield::core::invalidArgument("curves = " + std::to_string(curves) +
                                            " and segments = " + std::to_string(segments) +
                                            " must be >= 1");
    }
    if (border_cells < 0 || major_blind_cells < 1 || min_frontier_cells < 1) {
      return orfield::core::invalidArgument(
          "border_cells >= 0, major_blind_cells >= 1 and min_frontier_cells >= 1 are required");
    }
    return Status::ok();
  }
};

// Blind cells: never observed (BEV density 0) and not free; none without a BEV of the grid.
orfield::core::Grid<std::uint8_t> blindCells(const orfield::core::Observation& obs) {
  const orfield::core::Grid<std::uint8_t>& free = *obs.free_space;
  orfield::core::Grid<std::uint8_t> blind(free.geometry(), 0);
  if (obs.bev.empty() || !(obs.bev.geometry() == free.geometry())) return blind;
  for (std::size_t k = 0; k < blind.size(); ++k) {
    blind.data()[k] = (obs.bev.data()[k][2] == 0.f && !free.data()[k]) ? 1 : 0;
  }
  return blind;
}

// One waypoint per frontier cluster: the cluster cell nearest the cluster's centroid (ego frame).
std::vector<Eigen::Vector2d> frontierWaypoints(const orfield::core::Observation& obs,
                                               const Params& p) {
  orfield::observe::TrainingLabelParams lp;
  lp.border_cells = p.border_cells;
  lp.major_blind_cells = p.major_blind_cells;
  lp.min_frontier_cells = p.min_frontier_cells;
  const orfield::core::Grid<std::uint8_t>& free = *obs.free_space;
  const orfield::core::GridGeometry& g = free.geometry();
  int n = 0;
  const auto ids = orfield::observe::frontierClusters(free, blindCells(obs), lp, &n);
  std::vector<Eigen::Vector2d> sum(n + 1, Eigen::Vector2d::Zero());
  std::vector<int> count(n + 1, 0);
  for (int r = 0; r < g.rows; ++r) {
    for (int c = 0; c < g.cols; ++c) {
      const int id = ids.at(r, c);
      if (id > 0) sum[id] += Eigen::Vector2d(r, c), ++count[id];
    }
  }
  std::vector<double> best_d(n + 1, INFINITY);
  std::vector<orfield::core::CellIndex> best(n + 1);
  for (int r = 0; r < g.rows; ++r) {
    for (int c = 0; c < g.cols; ++c) {
      const int id = ids.at(r, c);
      if (id <= 0) continue;
      const double d = (Eigen::Vector2d(r, c) - sum[id] / count[id]).squaredNorm();
      if (d < best_d[id]) best_d[id] = d, best[id] = {r, c};
    }
  }
  std::vector<Eigen::Vector2d> out;
  for (int id = 1; id <= n; ++id) out.push_back(g.centreOf(best[id]));
  return out;
}

// The input checks: a finite start, a free space of cells, a finite route window.
Status checkInput(const orfield::plugin::PlanRequest& request, orfield::plugin::PlanDebug* debug) {
  const orfield::core::Pose2& s = request.start;
  if (!std::isfinite(s.x) || !std::isfinite(s.y) || !std::isfinite(s.yaw)) {
    debug->status = PlanStatus::kInvalidStart;
    return orfield::core::invalidArgument("segmentation: the start pose is not finite");
  }
  debug->status = PlanStatus::kInvalidInput;
  const orfield::core::Observation* obs = request.observation;
  if (obs == nullptr || !obs->free_space || obs->free_space->empty()) {
    return orfield::core::invalidArgument(
        "segmentation plans on the observation's free space, and this observation has none: set "
        "observation.free_space (labels or geometric) in the experiment");
  }
  if (obs->route_window.empty()) {
    return orfield::core::invalidArgument(
        "segmentation needs an observation with a route_window (its last point is the OSM goal)");
  }
  for (const Eigen::Vector2d& p : obs->route_window.points) {
    if (!p.allFinite()) {
      return orfield::core::invalidArgument(
          "segmentation: the route window has a non-finite point");
    }
  }
  const orfield::core::Pose2& e = obs->ego_in_map;
  if (!std::isfinite(e.x) || !std::isfinite(e.y) || !std::isfinite(e.yaw)) {
    return orfield::core::invalidArgument("segmentation: observation.ego_in_map is not finite");
  }
  debug->status = PlanStatus::kNoSolution;
  return Status::ok();
}

// The goal of this frame and how it was found.
struct Goal {
  Eigen::Vector2d point = Eigen::Vector2d::Zero();
  bool waypoint = false;  // false: the OSM goal (no waypoint within fallback_distance_m)
  int frontiers = 0;      // waypoints found
  int candidates = 0;     // of them within fallback_distance_m of the OSM goal
  int history = 0;        // past choices that entered the change term
  ScoredWaypoint chosen;
};

Goal chooseGoal(const orfield::core::Observation& obs, const Eigen::Vector2d& start,
                const std::vector<Eigen::Vector2d>& recent, const Params& p) {
  const Eigen::Vector2d osm_goal = obs.route_window.points.back();
  Goal goal;
  goal.point = osm_goal;
  goal.history = static_cast<int>(recent.size());
  const std::vector<Eigen::Vector2d> all = frontierWaypoints(obs, p);
  goal.frontiers = static_cast<int>(all.size());
  std::vector<Eigen::Vector2d> near;
  for (const Eigen::Vector2d& w : all) {
    if ((w - osm_goal).norm() <= p.fallback_distance_m) near.push_back(w);
  }
  goal.candidates = static_cast<int>(near.size());
  const std::vector<ScoredWaypoint> scored =
      scoreWaypoints(near, start, osm_goal, recent, p.weights);
  const int best = bestWaypoint(scored);
  if (best >= 0) {
    goal.chosen = scored[static_cast<std::size_t>(best)];
    goal.point = goal.chosen.point;
    goal.waypoint = true;
  }
  return goal;
}

// The history in the runner's slot (null: none kept); a slot of another type starts afresh.
History* historyIn(std::any* state) {
  if (state == nullptr) return nullptr;
  if (History* h = std::any_cast<History>(state)) return h;
  *state = History{};
  return std::any_cast<History>(state);
}

struct Curve {
  orfield::core::Path path;
  double traversable = 0.0;  // fraction of the samples on free cells (outside the grid: not)
  double score = -INFINITY;
};

Curve sampleCurve(const Eigen::Vector2d& p0, const Eigen::Vector2d& p1, const Eigen::Vector2d& p2,
                  int segments, const orfield::core::Grid<std::uint8_t>& free) {
  const orfield::core::GridGeometry& g = free.geometry();
  Curve c;
  c.path.points.reserve(static_cast<std::size_t>(segments) + 1);
  int on_free = 0;
  for (int i = 0; i <= segments; ++i) {
    const double t = static_cast<double>(i) / segments, s = 1.0 - t;
    const Eigen::Vector2d q = s * s * p0 + 2.0 * s * t * p1 + t * t * p2;
    c.path.points.push_back(q);
    const orfield::core::CellIndex cell = g.cellOf(q);
    if (g.contains(cell) && free.at(cell)) ++on_free;
  }
  c.traversable = static_cast<double>(on_free) / (segments + 1);
  const double length = c.path.lengthM();
  c.score = c.traversable + (length > 1e-9 ? 1.0 / length : 0.0);
  return c;
}

struct CurveSearch {
  int curves = 0;            // curves evaluated
  double traversable = 0.0;  // the chosen one's traversable fraction
};

class SegmentationPlanner : public orfield::plugin::Planner {
 public:
  Status configure(const orfield::plugin::PluginContext& context) override {
    const YAML::Node& p = context.params;
    params_.weights.osm = p["weight_osm"].as<double>();
    params_.weights.distance = p["weight_distance"].as<double>();
    params_.weights.angle = p["weight_angle"].as<double>();
    params_.weights.change = p["weight_change"].as<double>();
    params_.window_s = p["window_s"].as<double>();
    params_.fallback_distance_m = p["fallback_distance_m"].as<double>();
    params_.curves = p["curves"].as<int>();
    params_.control_range_m = p["control_range_m"].as<double>();
    params_.segments = p["segments"].as<int>();
    params_.border_cells = p["border_cells"].as<int>();
    params_.major_blind_cells = p["major_blind_cells"].as<int>();
    params_.min_frontier_cells = p["min_frontier_cells"].as<int>();
    params_.record_candidates = p["record_candidates"].as<bool>();
    return params_.validate().withContext("planners." + context.id);
  }

  Status plan(const orfield::plugin::PlanRequest& request,
              orfield::plugin::PlanResult* result) override {
    const auto t0 = std::chrono::steady_clock::now();
    auto elapsed_ms = [&] {
      return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
          .count();
    };
    if (result == nullptr) return orfield::core::invalidArgument("result must not be null");
    *result = {};
    ORFIELD_RETURN_IF_ERROR(checkInput(request, &result->debug));
    const orfield::core::Observation& obs = *request.observation;
    const Eigen::Vector2d start = request.start.translation();
    // The temporal window needs the frame's time; without the frame no history is kept.
    History* history = obs.frame ? historyIn(request.state) : nullptr;
    const double now_s = obs.frame ? obs.frame->stamp_s : 0.0;
    const std::vector<Eigen::Vector2d> recent =
        history ? recentChoicesInEgo(*history, obs.ego_in_map, now_s, params_.window_s)
                : std::vector<Eigen::Vector2d>{};
    const Goal goal = chooseGoal(obs, start, recent, params_);
    if (history) rememberChoice(history, obs.ego_in_map, now_s, params_.window_s, goal.point);
    const CurveSearch search = bestCurve(request, start, goal.point, elapsed_ms, result);
    auto& debug = result->debug;
    debug.iterations = search.curves;
    debug.status = goal.waypoint && search.traversable == 1.0 ? PlanStatus::kExactSolution
                                                              : PlanStatus::kApproximateSolution;
    debug.note = noteOf(goal, search);
    debug.energy = std::numeric_limits<double>::quiet_NaN();  // field-free: no energy
    debug.time_ms = elapsed_ms();
    return Status::ok();
  }

 private:
  // The best of params_.curves random quadratic Beziers start -> goal, control point the chord's
  // midpoint + U(-r, r) per axis; stops early (after one) when the budget runs out.
  template <class Elapsed>
  CurveSearch bestCurve(const orfield::plugin::PlanRequest& request, const Eigen::Vector2d& start,
                        const Eigen::Vector2d& goal, const Elapsed& elapsed_ms,
                        orfield::plugin::PlanResult* result) const {
    std::mt19937_64 rng(request.seed);
    std::uniform_real_distribution<double> offset(-params_.control_range_m,
                                                  params_.control_range_m);
    const Eigen::Vector2d mid = 0.5 * (start + goal);
    Curve best;
    int done = 0;
    for (; done < params_.curves; ++done) {
      if (done > 0 && elapsed_ms() > request.time_budget_ms) break;
      const double dx = offset(rng), dy = offset(rng);
      Curve c = sampleCurve(start, mid + Eigen::Vector2d(dx, dy), goal, params_.segments,
                            *request.observation->free_space);
      if (params_.record_candidates) result->debug.candidates.push_back(c.path);
      if (c.score > best.score) best = std::move(c);
    }
    result->path = std::move(best.path);
    return {done, best.traversable};
  }

  std::string noteOf(const Goal& goal, const CurveSearch& search) const {
    char buf[320];
    if (goal.waypoint) {
      std::snprintf(buf, sizeof buf,
                    "segmentation: waypoint (%.2f, %.2f) of %d candidates (%d frontiers), score "
                    "%.3f (osm %.3f, distance %.3f, angle %.3f, change %.3f), history %d; best "
                    "of %d curves, traversable %.3f",
                    goal.point.x(), goal.point.y(), goal.candidates, goal.frontiers,
                    goal.chosen.score, goal.chosen.goodness.osm_m, goal.chosen.goodness.distance_m,
                    goal.chosen.goodness.angle_rad, goal.chosen.goodness.change_m, goal.history,
                    search.curves, search.traversable);
    } else {
      std::snprintf(buf, sizeof buf,
                    "segmentation: fell back to the OSM goal (%.2f, %.2f): none of %d frontier "
                    "waypoints within %.1f m of it, history %d; best of %d curves, traversable "
                    "%.3f",
                    goal.point.x(), goal.point.y(), goal.frontiers, params_.fallback_distance_m,
                    goal.history, search.curves, search.traversable);
    }
    return buf;
  }

  Params params_;
};

}  // namespace orfield_segmentation

ORFIELD_REGISTER_PLANNER(orfield_segmentation::SegmentationPlanner, "segmentation",
                         "Se.: scored frontier waypoint of the free space, best random quadratic "
                         "Bezier to it")
