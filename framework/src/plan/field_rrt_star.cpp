// Field-RRT* on an own compact tree (rrt_tree.hpp).
#include "orfield/plan/field_rrt_star.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "orfield/plan/field_filters.hpp"
#include "orfield/plan/planning_circle.hpp"
#include "plan_common.hpp"
#include "rrt_tree.hpp"

namespace orfield::plan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
using detail::Search;
using detail::Tree;

}  // namespace

core::Status FieldRrtStarParams::validate() const {
  if (iterations < 0 || iterations > 1000000) {
    return core::invalidArgument("iterations = " + std::to_string(iterations) +
                                 " must be in [0, 1000000]");
  }
  ORFIELD_RETURN_IF_ERROR(detail::checkRange("radius_m", radius_m, 0.1, 1000.0));
  ORFIELD_RETURN_IF_ERROR(detail::checkRange("step_m", step_m, 0.01, 100.0));
  ORFIELD_RETURN_IF_ERROR(
      detail::checkRange("neighbour_radius_m", neighbour_radius_m, 0.01, 100.0));
  ORFIELD_RETURN_IF_ERROR(detail::checkRange("root_cone_deg", root_cone_deg, 1.0, 180.0));
  ORFIELD_RETURN_IF_ERROR(detail::checkRange("target_phase_share", target_phase_share, 0.0, 0.9));
  return EnergyOptions{obstacle_weight, nullptr}.validate();
}

core::Expected<FieldRrtStarParams> fieldRrtStarProfile(std::string_view name) {
  FieldRrtStarParams p;
  if (name == "paper_kitti") {
    p.step_m = 1.0;
    p.neighbour_radius_m = 2.0;
  } else if (name == "paper_campus") {
    p.step_m = 0.75;
    p.neighbour_radius_m = 1.5;
  } else if (name == "authors_code") {
    // 0.05 and 0.1 of 2 x 62 cells of 0.32 m (method-reference §5.2).
    p.step_m = 0.05 * 2 * 62 * 0.32;
    p.neighbour_radius_m = 0.1 * 2 * 62 * 0.32;
    p.radius_m = 62 * 0.32;
    p.downsample = true;
  } else {
    return core::invalidArgument("field_rrt_star profile '" + std::string(name) +
                                 "' is unknown (paper_kitti, paper_campus, authors_code)");
  }
  return p;
}

core::Status planFieldRrtStar(const plugin::PlanRequest& request, const FieldRrtStarParams& params,
                              plugin::PlanResult* result) {
  const detail::Stopwatch clock;
  ORFIELD_RETURN_IF_ERROR(detail::checkRequest(request, result, /*needs_field=*/true));
  ORFIELD_RETURN_IF_ERROR(params.validate());
  plugin::PlanDebug& debug = result->debug;
  const core::OrField& full = *request.field;
  const core::Grid<std::uint8_t>* free = detail::matchingFreeSpace(request);
  if (params.obstacle_weight > 0.0 && free == nullptr) {
    debug.note = "obstacle_weight set but no matching free space: field energy only; ";
  }
  const bool coarse = params.downsample && full.geometry().rows >= 2 && full.geometry().cols >= 2;
  core::OrField coarse_field;
  core::Grid<std::uint8_t> coarse_free;
  if (coarse) {
    coarse_field = downsampleField2(full);
    if (free != nullptr) coarse_free = downsampleFreeSpace2(*free);
  }
  const core::OrField& field = coarse ? coarse_field : full;
  const core::Grid<std::uint8_t>* search_free = coarse && free ? &coarse_free : free;
  const FieldEnergy energy(field, {params.obstacle_weight, search_free});

  const Eigen::Vector2d root = request.start.translation();
  const double bucket = std::max(params.neighbour_radius_m, 0.05 * params.radius_m);
  Tree tree(root, params.radius_m + params.step_m, bucket);
  Search search{
      energy, tree, request.start.heading(), std::cos(params.root_cone_deg * M_PI / 180.0), {}};
  std::mt19937_64 rng(request.seed);

  // Phase 1: grow the tree until the iterations or the phase's share of the budget are spent.
  const double grow_budget = request.time_budget_ms * (1.0 - params.target_phase_share);
  int drawn = 0;
  bool cut = false;
  for (; drawn < params.iterations; ++drawn) {
    if (drawn % 16 == 0 && clock.ms() > grow_budget) {
      cut = true;
      break;
    }
    const double rr = params.radius_m * std::sqrt(detail::uniform01(rng));
    const double phi = 2.0 * M_PI * detail::uniform01(rng);
    const Eigen::Vector2d sample = root + rr * Eigen::Vector2d(std::cos(phi), std::sin(phi));
    const int near = tree.nearest(sample);
    const Eigen::Vector2d from = tree.node(near).p;
    const double d = (sample - from).norm();
    if (!(d > 1e-9)) continue;
    const Eigen::Vector2d q =
        d <= params.step_m ? sample : from + (sample - from) * (params.step_m / d);
    tree.near(q, params.neighbour_radius_m, &search.neighbours);
    double cost = kInf;
    const int parent = search.chooseParent(q, near, &cost);
    if (parent < 0) continue;
    const int id = tree.add(q, parent, cost);
    search.rewire(id);
  }

  // Phase 2: pseudo targets, every cell of the planning circle connected by choose-parent.
  const std::vector<core::CellIndex> ring =
      planningCircleCells(field.geometry(), root, params.radius_m);
  double best_cost = kInf;
  int best_parent = -1;
  Eigen::Vector2d best_target = root;
  std::size_t tried = 0;
  for (const core::CellIndex& cell : ring) {
    if (tried > 0 && tried % 16 == 0 && clock.ms() > request.time_budget_ms) {
      cut = true;
      break;
    }
    ++tried;
    const Eigen::Vector2d t = field.geometry().centreOf(cell);
    tree.near(t, params.neighbour_radius_m, &search.neighbours);
    double cost = kInf;
    const int parent =
        search.chooseParent(t, search.neighbours.empty() ? tree.nearest(t) : -1, &cost);
    if (parent >= 0 && cost < best_cost) best_cost = cost, best_parent = parent, best_target = t;
  }

  if (params.record_tree) {
    debug.tree.reserve(tree.size());
    for (int i = 1; i < tree.size(); ++i) {
      debug.tree.push_back(core::Path{{tree.node(tree.node(i).parent).p, tree.node(i).p}});
    }
  }
  debug.iterations = drawn;
  if (best_parent < 0) {
    // Best effort (anytime): the straight line along the start heading to the planning circle.
    result->path.points = {root, root + params.radius_m * request.start.heading()};
    debug.energy = FieldEnergy(full, {params.obstacle_weight, free}).path(result->path);
    debug.status = plugin::PlanStatus::kTimeout;
    debug.time_ms = clock.ms();
    debug.note += "no pseudo target could be connected; best effort: straight ahead";
    return core::Status::ok();
  }
  std::vector<Eigen::Vector2d> reversed{best_target};
  for (int n = best_parent; n >= 0; n = tree.node(n).parent) reversed.push_back(tree.node(n).p);
  result->path.points.assign(reversed.rbegin(), reversed.rend());
  debug.energy =
      coarse ? FieldEnergy(full, {params.obstacle_weight, free}).path(result->path) : best_cost;
  debug.status =
      cut ? plugin::PlanStatus::kApproximateSolution : plugin::PlanStatus::kExactSolution;
  debug.note +=
      std::to_string(tree.size() - 1) + " nodes, " + std::to_string(tried) + " of " +
      std::to_string(ring.size()) + " pseudo targets" + (cut ? ", time budget ran out" : "") +
      (coarse ? ", searched on 2x2 block means (search energy " + std::to_string(best_cost) + ")"
              : "");
  debug.time_ms = clock.ms();
  return core::Status::ok();
}

}  // namespace orfield::plan
