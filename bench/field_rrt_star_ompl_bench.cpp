// Field-RRT* on OMPL, the alternative the field_rrt_star plugin was measured against: OMPL's
// RRTstar with an asymmetric OptimizationObjective whose motion cost is the field energy of the
// segment (plan::FieldEnergy, the plugin's own energy) and a goal region outside the 20 m planning
// circle, 1000 iterations, step 1 m (the paper_kitti profile), on the same 15 x 15 filtered
// left-turn field as planners_bench. Compare with `field_rrt_star/paper_kitti/400x400` there:
// time per plan and the energy of the chosen path (plugins/planners/field_rrt_star/README.md).
#include <benchmark/benchmark.h>

#include <ompl/base/Goal.h>
#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/objectives/StateCostIntegralObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <cmath>

#include "orfield/plan/field_energy.hpp"
#include "orfield/plan/field_filters.hpp"
#include "orfield/plan/synthetic_fields.hpp"

namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

constexpr double kRadiusM = 20.0;

Eigen::Vector2d point(const ob::State* s) {
  const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
  return {v->values[0], v->values[1]};
}

// Cost of a motion = the field energy of the cells it crosses (asymmetric: a -> b).
class FieldObjective : public ob::OptimizationObjective {
 public:
  FieldObjective(const ob::SpaceInformationPtr& si, const orfield::plan::FieldEnergy& energy)
      : ob::OptimizationObjective(si), energy_(energy) {
    description_ = "field energy";
  }
  ob::Cost stateCost(const ob::State*) const override { return ob::Cost(0.0); }
  ob::Cost motionCost(const ob::State* a, const ob::State* b) const override {
    return ob::Cost(energy_.segment(point(a), point(b)));
  }

 private:
  const orfield::plan::FieldEnergy& energy_;
};

// Reached when the state lies on or outside the planning circle (0.5 m tolerance).
class OutsideCircle : public ob::GoalRegion {
 public:
  explicit OutsideCircle(const ob::SpaceInformationPtr& si) : ob::GoalRegion(si) {
    setThreshold(0.5);
  }
  double distanceGoal(const ob::State* s) const override {
    return std::max(0.0, kRadiusM - point(s).norm());
  }
};

void omplFieldRrtStar(benchmark::State& state) {
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  const auto geometry = orfield::core::GridGeometry::centred(0.16, 400, 400);
  const auto field = *orfield::plan::uniformFilter(orfield::plan::leftTurnField(geometry), 15);
  const orfield::plan::FieldEnergy energy(field);
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  bounds.setLow(-kRadiusM);
  bounds.setHigh(kRadiusM);
  space->setBounds(bounds);
  double path_energy = 0.0, vertices = 0.0;
  bool solved = false;
  for (auto _ : state) {
    ompl::RNG::setSeed(1);
    og::SimpleSetup ss(space);
    ss.setStateValidityChecker([](const ob::State*) { return true; });  // extend_area 2: no walls
    const ob::SpaceInformationPtr si = ss.getSpaceInformation();
    si->setStateValidityCheckingResolution(0.16 / (2.0 * kRadiusM));
    ob::ScopedState<> start(space);
    start[0] = 0.0;
    start[1] = 0.0;
    ss.setStartState(start);
    ss.setGoal(std::make_shared<OutsideCircle>(si));
    ss.setOptimizationObjective(std::make_shared<FieldObjective>(si, energy));
    auto planner = std::make_shared<og::RRTstar>(si);
    planner->setRange(1.0);  // the paper's step
    planner->setGoalBias(0.0);
    ss.setPlanner(planner);
    ss.setup();
    ob::IterationTerminationCondition iterations(1000);
    solved = static_cast<bool>(ss.solve(iterations));
    if (solved) {
      const og::PathGeometric& p = ss.getSolutionPath();
      orfield::core::Path path;
      for (std::size_t i = 0; i < p.getStateCount(); ++i)
        path.points.push_back(point(p.getState(i)));
      path_energy = energy.path(path);
    }
    ob::PlannerData data(si);
    planner->getPlannerData(data);
    vertices = static_cast<double>(data.numVertices());
  }
  state.counters["energy"] = solved ? path_energy : std::nan("");
  state.counters["vertices"] = vertices;
  state.counters["solved"] = solved ? 1.0 : 0.0;
}

}  // namespace

BENCHMARK(omplFieldRrtStar)
    ->Name("ompl_field_rrt_star/paper_kitti/400x400")
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
