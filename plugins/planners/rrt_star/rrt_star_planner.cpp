// rrt_star: the paper's Modular point planner (Mo.). Profile authors_exact (the default) runs it
// as the authors did (method-reference §5.4 row `ogm`): their RRT* in shortest-path mode, tree
// restricted to drivable cells, path to the node nearest the last local OSM point
// (orfield::plan::planAuthorsRrt). Profile ompl: OMPL's RRT*, shortest path from the start to
// that point with a validity checker on the free space. OMPL stays inside this file; OMPL's
// console goes to the plugin's logger.
#include <ompl/base/PlannerData.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/samplers/UniformValidStateSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "orfield/log/logging.hpp"
#include "orfield/plan/authors_rrt.hpp"
#include "orfield/plan/field_energy.hpp"
#include "orfield/plugin/register.hpp"

namespace orfield_rrt_star {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using orfield::core::Status;
using orfield::plugin::PlanStatus;

struct Params {
  int iterations = 1000;
  double range_m = 1.0;
  double goal_tolerance_m = 1.0;
  double goal_bias = 0.05;
  double max_target_distance_m = 20.0;
  double rewire_factor = 1.1;

  Status validate() const {
    if (iterations < 1) return orfield::core::invalidArgument("iterations must be >= 1");
    if (!(range_m > 0.0)) {
      return orfield::core::invalidArgument("range_m = " + std::to_string(range_m) +
                                            " must be > 0");
    }
    if (!(goal_tolerance_m > 0.0)) {
      return orfield::core::invalidArgument(
          "goal_tolerance_m = " + std::to_string(goal_tolerance_m) + " must be > 0");
    }
    if (!(goal_bias >= 0.0 && goal_bias <= 1.0)) {
      return orfield::core::invalidArgument("goal_bias = " + std::to_string(goal_bias) +
                                            " must be in [0, 1]");
    }
    return Status::ok();
  }
};

// Uniform sampler with its own seeded generator, so that one seed gives one path.
class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint32_t seed)
      : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

class SeededRrtStar : public og::RRTstar {
 public:
  SeededRrtStar(const ob::SpaceInformationPtr& si, std::uint32_t seed) : og::RRTstar(si) {
    rng_.setLocalSeed(seed);
  }
};

PlanStatus toPlanStatus(ob::PlannerStatus s) {
  switch (ob::PlannerStatus::StatusType(s)) {
    case ob::PlannerStatus::EXACT_SOLUTION:
      return PlanStatus::kExactSolution;
    case ob::PlannerStatus::APPROXIMATE_SOLUTION:
      return PlanStatus::kApproximateSolution;
    case ob::PlannerStatus::TIMEOUT:
      return PlanStatus::kTimeout;
    case ob::PlannerStatus::INVALID_START:
      return PlanStatus::kInvalidStart;
    case ob::PlannerStatus::INVALID_GOAL:
      return PlanStatus::kInvalidInput;
    default:
      return PlanStatus::kNoSolution;
  }
}

// The local target: the route window's last point, pulled back along its bearing to
// max_target_distance_m. Errors (no route, non-finite start or target) fill debug.status.
Status localTarget(const orfield::plugin::PlanRequest& request, const Params& params,
                   orfield::plugin::PlanDebug* debug, Eigen::Vector2d* target) {
  const orfield::core::Pose2& s = request.start;
  if (!std::isfinite(s.x) || !std::isfinite(s.y) || !std::isfinite(s.yaw)) {
    debug->status = PlanStatus::kInvalidStart;
    return orfield::core::invalidArgument("start pose is not finite");
  }
  const orfield::core::Observation* obs = request.observation;
  if (obs == nullptr || obs->route_window.empty()) {
    debug->status = PlanStatus::kInvalidInput;
    return orfield::core::invalidArgument(
        "rrt_star needs an observation with a route_window (its last point is the local target)");
  }
  *target = obs->route_window.points.back();
  if (!target->allFinite()) {
    debug->status = PlanStatus::kInvalidInput;
    return orfield::core::invalidArgument("the route window's last point is not finite");
  }
  const Eigen::Vector2d start = s.translation();
  if ((*target - start).norm() > params.max_target_distance_m) {
    *target = start + (*target - start).normalized() * params.max_target_distance_m;
  }
  return Status::ok();
}

// The plane bounded by the free space's grid, else the field's grid, else a square around the
// start, with a sampler seeded for this request.
std::shared_ptr<ob::RealVectorStateSpace> makeSpace(const orfield::plugin::PlanRequest& request,
                                                    const orfield::core::Grid<std::uint8_t>* free,
                                                    const Params& params, std::uint32_t seed) {
  const orfield::core::GridGeometry* g = free ? &free->geometry()
                                         : (request.field && !request.field->empty())
                                             ? &request.field->geometry()
                                             : nullptr;
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  if (g != nullptr) {
    bounds.setLow(0, g->front_m - g->rows * g->resolution_m);
    bounds.setHigh(0, g->front_m);
    bounds.setLow(1, g->left_m - g->cols * g->resolution_m);
    bounds.setHigh(1, g->left_m);
  } else {
    const Eigen::Vector2d start = request.start.translation();
    const double r = params.max_target_distance_m + params.range_m;
    bounds.setLow(0, start.x() - r), bounds.setHigh(0, start.x() + r);
    bounds.setLow(1, start.y() - r), bounds.setHigh(1, start.y() + r);
  }
  space->setBounds(bounds);
  space->setStateSamplerAllocator([seed](const ob::StateSpace* sp) -> ob::StateSamplerPtr {
    return std::make_shared<SeededSampler>(sp, seed);
  });
  return space;
}

// A state is valid on a drivable cell of the free space (every state without one), checked at
// the free space's cell size along motions.
void setValidity(const ob::SpaceInformationPtr& si, const orfield::core::Grid<std::uint8_t>* free,
                 double max_extent) {
  si->setStateValidityChecker([free](const ob::State* state) {
    if (free == nullptr) return true;
    const auto* v = state->as<ob::RealVectorStateSpace::StateType>();
    const orfield::core::CellIndex c = free->geometry().cellOf({v->values[0], v->values[1]});
    return free->contains(c) && free->at(c) != 0;
  });
  const double cell = free ? free->geometry().resolution_m : 0.16;
  si->setStateValidityCheckingResolution(cell / max_extent);
  si->setup();
}

std::shared_ptr<SeededRrtStar> makePlanner(const ob::SpaceInformationPtr& si,
                                           const ob::ProblemDefinitionPtr& pdef,
                                           const Params& params, std::uint32_t seed) {
  auto planner = std::make_shared<SeededRrtStar>(si, seed);
  planner->setRange(params.range_m);
  planner->setGoalBias(params.goal_bias);
  planner->setRewireFactor(params.rewire_factor);
  planner->setProblemDefinition(pdef);
  planner->setup();
  return planner;
}

// Stops at the time left or at `iterations`, whichever comes first.
ob::PlannerTerminationCondition terminationCondition(const SeededRrtStar& planner, double left_s,
                                                     int iterations) {
  const SeededRrtStar* raw = &planner;
  return ob::plannerOrTerminationCondition(ob::timedPlannerTerminationCondition(left_s),
                                           ob::PlannerTerminationCondition([raw, iterations] {
                                             return static_cast<int>(raw->numIterations()) >=
                                                    iterations;
                                           }));
}

// The solution's states as the result path, and a note on the outcome.
void collectPath(ob::PlannerStatus status, const ob::ProblemDefinition& pdef, int iterations,
                 const Eigen::Vector2d& target, orfield::plugin::PlanResult* result) {
  auto& debug = result->debug;
  if (status != ob::PlannerStatus::EXACT_SOLUTION &&
      status != ob::PlannerStatus::APPROXIMATE_SOLUTION) {
    debug.note = std::string("OMPL: ") + status.asString();
    return;
  }
  auto* path = pdef.getSolutionPath()->as<og::PathGeometric>();
  for (const ob::State* st : path->getStates()) {
    const auto* v = st->as<ob::RealVectorStateSpace::StateType>();
    result->path.points.emplace_back(v->values[0], v->values[1]);
  }
  if (debug.iterations < iterations) debug.note = "time budget ran out; ";
  debug.note += "target (" + std::to_string(target.x()) + ", " + std::to_string(target.y()) +
                "), length " + std::to_string(result->path.lengthM()) + " m";
}

// Best effort when OMPL found nothing (the budget ran out first): the start and the farthest
// point towards the target that the straight line from the start reaches through valid states
// (checked every half cell), or the start alone when the first step is already blocked.
void straightLineFallback(const ob::SpaceInformationPtr& si, const Eigen::Vector2d& start,
                          const Eigen::Vector2d& target, double cell_m,
                          orfield::plugin::PlanResult* result) {
  const double length = (target - start).norm();
  const int steps = std::clamp(static_cast<int>(std::ceil(length / (0.5 * cell_m))), 1, 100000);
  ob::ScopedState<ob::RealVectorStateSpace> state(si->getStateSpace());
  Eigen::Vector2d reached = start;
  for (int i = 1; i <= steps; ++i) {
    const Eigen::Vector2d p = start + (target - start) * (static_cast<double>(i) / steps);
    state[0] = p.x(), state[1] = p.y();
    if (!si->isValid(state.get())) break;
    reached = p;
  }
  result->path.points = {start};
  if (reached != start) result->path.points.push_back(reached);
  result->debug.note += "; best effort: straight line towards the target, " +
                        std::to_string((reached - start).norm()) + " m of it valid";
}

// The tree's edges, for pictures.
void collectTree(const og::RRTstar& planner, const ob::SpaceInformationPtr& si,
                 orfield::plugin::PlanDebug* debug) {
  ob::PlannerData data(si);
  planner.getPlannerData(data);
  for (unsigned i = 0; i < data.numVertices(); ++i) {
    std::vector<unsigned> edges;
    data.getEdges(i, edges);
    const auto* a = data.getVertex(i).getState()->as<ob::RealVectorStateSpace::StateType>();
    for (unsigned j : edges) {
      const auto* b = data.getVertex(j).getState()->as<ob::RealVectorStateSpace::StateType>();
      debug->tree.push_back(orfield::core::Path{{Eigen::Vector2d(a->values[0], a->values[1]),
                                                 Eigen::Vector2d(b->values[0], b->values[1])}});
    }
  }
}

class RrtStarPlanner : public orfield::plugin::Planner {
 public:
  Status configure(const orfield::plugin::PluginContext& context) override {
    const YAML::Node& p = context.params;
    exact_ = p["profile"].as<std::string>() == "authors_exact";
    exact_params_ = orfield::plan::authorsModularParams();
    exact_params_.iterations = p["iterations"].as<int>();
    seed_ = context.seed;
    // authors_exact uses only iterations (its schema `sets` leaves the OMPL keys out).
    if (exact_) return exact_params_.validate().withContext("planners." + context.id);
    params_.iterations = p["iterations"].as<int>();
    params_.range_m = p["range_m"].as<double>();
    params_.goal_tolerance_m = p["goal_tolerance_m"].as<double>();
    params_.goal_bias = p["goal_bias"].as<double>();
    params_.max_target_distance_m = p["max_target_distance_m"].as<double>();
    params_.rewire_factor = p["rewire_factor"].as<double>();
    if (context.logger) orfield::log::routeOmplOutput(context.logger);
    return params_.validate().withContext("planners." + context.id);
  }

  Status plan(const orfield::plugin::PlanRequest& request,
              orfield::plugin::PlanResult* result) override {
    if (exact_) return orfield::plan::planAuthorsRrt(request, exact_params_, result);
    return planOmpl(request, result);
  }

 private:
  // OMPL's RRT*, shortest path from the start to the local target (its stages are the functions
  // above).
  Status planOmpl(const orfield::plugin::PlanRequest& request,
                  orfield::plugin::PlanResult* result) {
    const auto t0 = std::chrono::steady_clock::now();
    auto elapsed_ms = [&] {
      return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
          .count();
    };
    if (result == nullptr) return orfield::core::invalidArgument("result must not be null");
    result->path.points.clear();
    result->debug = {};
    auto& debug = result->debug;
    Eigen::Vector2d target;
    if (Status st = localTarget(request, params_, &debug, &target); !st.isOk()) return st;
    const orfield::core::Observation* obs = request.observation;
    const orfield::core::Grid<std::uint8_t>* free =
        obs->free_space && !obs->free_space->empty() ? &*obs->free_space : nullptr;
    const std::uint32_t seed = static_cast<std::uint32_t>(request.seed ^ (seed_ << 1)) | 1u;
    auto space = makeSpace(request, free, params_, seed);
    // SimpleSetup makes the SpaceInformation inside libompl: OMPL's static SelfConfig registry
    // keeps a weak reference to it until process exit, after this plugin may be unloaded, so its
    // shared_ptr control block must not live in this library.
    og::SimpleSetup setup(space);
    const ob::SpaceInformationPtr si = setup.getSpaceInformation();
    setValidity(si, free, space->getMaximumExtent());
    const ob::ProblemDefinitionPtr pdef = setup.getProblemDefinition();
    ob::ScopedState<ob::RealVectorStateSpace> start_state(space), goal_state(space);
    start_state[0] = request.start.x, start_state[1] = request.start.y;
    goal_state[0] = target.x(), goal_state[1] = target.y();
    pdef->setStartAndGoalStates(start_state, goal_state, params_.goal_tolerance_m);
    pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));

    auto planner = makePlanner(si, pdef, params_, seed);
    const double left_s = std::max(0.0, request.time_budget_ms - elapsed_ms()) / 1000.0;
    const ob::PlannerStatus status =
        planner->solve(terminationCondition(*planner, left_s, params_.iterations));
    debug.iterations = static_cast<int>(planner->numIterations());
    debug.status = toPlanStatus(status);
    collectPath(status, *pdef, params_.iterations, target, result);
    if (result->path.empty() && status != ob::PlannerStatus::INVALID_START) {
      straightLineFallback(si, request.start.translation(), target,
                           free ? free->geometry().resolution_m : 0.16, result);
    }
    if (request.field != nullptr && orfield::plan::validatePlanningField(request.field).isOk() &&
        !result->path.empty()) {
      debug.energy = orfield::plan::FieldEnergy(*request.field).path(result->path);
    }
    collectTree(*planner, si, &debug);
    debug.time_ms = elapsed_ms();
    if (status == ob::PlannerStatus::INVALID_START) {
      return orfield::core::failedPrecondition("rrt_star: the start cell is not drivable");
    }
    return Status::ok();
  }

  Params params_;
  bool exact_ = true;
  orfield::plan::AuthorsRrtParams exact_params_;
  std::uint64_t seed_ = 0;
};

}  // namespace orfield_rrt_star

ORFIELD_REGISTER_PLANNER(orfield_rrt_star::RrtStarPlanner, "rrt_star",
                         "Modular RRT*: shortest free-space path towards the local route target "
                         "(the authors' planner, or OMPL's)");
