// The method step (pipeline/stages/method_step.hpp) against a scripted planner: every failure kind
// has its one status word and names its stage, the planner gets the pair's field, budget, seed and
// state slot, and a path becomes a trajectory with one stamp per pose and the path's headings.
#include "orfield/pipeline/stages/method_step.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace orfield::pipeline {
namespace {

// Answers every plan() with `status` and `points` (a path along +x, 1 m apart), and keeps the
// request it was given.
class ScriptedPlanner : public plugin::Planner {
 public:
  core::Status configure(const plugin::PluginContext&) override { return core::Status::ok(); }
  core::Status plan(const plugin::PlanRequest& request, plugin::PlanResult* result) override {
    last = request;
    ++calls;
    if (!status.isOk()) return status;
    for (int k = 0; k < points; ++k) result->path.points.push_back({1.0 * k, 0.0});
    result->debug.status = plan_status;
    result->debug.note = "scripted";
    return core::Status::ok();
  }

  core::Status status;
  int points = 3;
  plugin::PlanStatus plan_status = plugin::PlanStatus::kExactSolution;
  plugin::PlanRequest last;
  int calls = 0;
};

MethodStep stepOf(const std::string& field) { return MethodStep{field, "P", 80.0, 42, nullptr}; }

FrameFields goodField(const std::string& id) {
  FrameFields fields;
  FieldResult fr;
  fr.ms = 2.5;
  fields.emplace(id, std::move(fr));
  return fields;
}

TEST(MethodStepTest, EveryStatusHasItsOneWord) {
  EXPECT_EQ(stepStatusName(StepStatus::kOk), "ok");
  EXPECT_EQ(stepStatusName(StepStatus::kReadFailed), "read_failed");
  EXPECT_EQ(stepStatusName(StepStatus::kObserveFailed), "observe_failed");
  EXPECT_EQ(stepStatusName(StepStatus::kFieldFailed), "field_failed");
  EXPECT_EQ(stepStatusName(StepStatus::kPlanFailed), "plan_failed");
  EXPECT_EQ(stepStatusName(StepStatus::kEmptyPath), "empty_path");
}

TEST(MethodStepTest, AFailedFieldIsFieldFailedAndThePlannerIsNotCalled) {
  ScriptedPlanner planner;
  FrameFields fields = goodField("F");
  fields.at("F").status = core::parseError("no route window");
  const MethodOutcome out = runMethod(&planner, stepOf("F"), core::Observation{}, fields);
  EXPECT_EQ(out.status, StepStatus::kFieldFailed);
  EXPECT_EQ(out.rowStatus(), "field_failed");
  EXPECT_EQ(out.field_ms, 2.5);
  EXPECT_EQ(planner.calls, 0);
  EXPECT_EQ(out.failure(stepOf("F")).message(), "field F: no route window");
}

TEST(MethodStepTest, AFieldNotComputedOnTheFrameIsFieldFailedNamingIt) {
  ScriptedPlanner planner;
  const MethodOutcome out = runMethod(&planner, stepOf("G"), core::Observation{}, goodField("F"));
  EXPECT_EQ(out.status, StepStatus::kFieldFailed);
  EXPECT_NE(out.error.message().find("'G'"), std::string::npos) << out.error.message();
  EXPECT_EQ(planner.calls, 0);
}

TEST(MethodStepTest, APlannerErrorIsPlanFailedWithThePlannersStatus) {
  ScriptedPlanner planner;
  planner.status = core::internalError("tree exhausted");
  const MethodOutcome out = runMethod(&planner, stepOf("F"), core::Observation{}, goodField("F"));
  EXPECT_EQ(out.status, StepStatus::kPlanFailed);
  EXPECT_EQ(out.rowStatus(), "plan_failed");
  EXPECT_EQ(out.error.message(), "tree exhausted");
  EXPECT_EQ(out.failure(stepOf("F")).message(), "planner P: tree exhausted");
}

TEST(MethodStepTest, AMissingPlannerIsPlanFailedNamingIt) {
  const MethodOutcome out = runMethod(nullptr, stepOf("none"), core::Observation{}, {});
  EXPECT_EQ(out.status, StepStatus::kPlanFailed);
  EXPECT_NE(out.error.message().find("'P'"), std::string::npos) << out.error.message();
}

TEST(MethodStepTest, FewerThanTwoPointsIsEmptyPathKeepingThePlan) {
  for (int points : {0, 1}) {
    ScriptedPlanner planner;
    planner.points = points;
    const MethodOutcome out = runMethod(&planner, stepOf("F"), core::Observation{}, goodField("F"));
    EXPECT_EQ(out.status, StepStatus::kEmptyPath) << points;
    EXPECT_EQ(out.rowStatus(), "empty_path");
    EXPECT_EQ(out.result.path.size(), static_cast<std::size_t>(points));
    EXPECT_EQ(out.result.debug.note, "scripted");
    EXPECT_NE(out.failure(stepOf("F")).message().find("planner P: a path of"), std::string::npos);
  }
}

TEST(MethodStepTest, AFrameThatNeverReachedItsMethodIsReadOrObserveFailed) {
  const MethodOutcome read =
      failedBeforeMethod(StepStatus::kReadFailed, core::parseError("000002.bin: 15 bytes"));
  EXPECT_EQ(read.rowStatus(), "read_failed");
  EXPECT_EQ(read.failure(stepOf("F")).message(), "read: 000002.bin: 15 bytes");
  const MethodOutcome observe =
      failedBeforeMethod(StepStatus::kObserveFailed, core::failedPrecondition("no route"));
  EXPECT_EQ(observe.rowStatus(), "observe_failed");
  EXPECT_EQ(observe.failure(stepOf("F")).message(), "observation: no route");
}

TEST(MethodStepTest, AnOkStepIsSpelledByThePlannersStatusAndGetsThePairsInputs) {
  ScriptedPlanner planner;
  planner.plan_status = plugin::PlanStatus::kApproximateSolution;
  const FrameFields fields = goodField("F");
  std::any state;
  MethodStep step = stepOf("F");
  step.state = &state;
  const MethodOutcome out = runMethod(&planner, step, core::Observation{}, fields);
  ASSERT_TRUE(out.ok());
  EXPECT_EQ(out.rowStatus(), "approximate_solution");
  EXPECT_TRUE(out.failure(step).isOk());
  EXPECT_EQ(out.field, &fields.at("F"));
  EXPECT_EQ(planner.last.field, &fields.at("F").field);
  EXPECT_EQ(planner.last.time_budget_ms, 80.0);
  EXPECT_EQ(planner.last.seed, 42u);
  EXPECT_EQ(planner.last.state, &state);
  EXPECT_EQ(out.result.path.size(), 3u);
}

TEST(MethodStepTest, AFieldFreeMethodPlansWithoutAField) {
  ScriptedPlanner planner;
  const MethodOutcome out = runMethod(&planner, stepOf("none"), core::Observation{}, {});
  ASSERT_TRUE(out.ok());
  EXPECT_EQ(out.field, nullptr);
  EXPECT_EQ(planner.last.field, nullptr);
  EXPECT_EQ(out.field_ms, 0.0);
  EXPECT_EQ(fieldIdsOf("none"), std::vector<std::string>{});
  EXPECT_EQ(fieldIdsOf("F"), std::vector<std::string>{"F"});
}

TEST(TrajectoryOfTest, OneStampPerPoseAndTheHeadingAlongThePath) {
  core::Path path;
  path.points = {{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}};
  const core::Trajectory t = trajectoryOf(path, 12.5);
  ASSERT_EQ(t.poses.size(), 4u);
  ASSERT_EQ(t.stamps_s.size(), 4u);
  for (double s : t.stamps_s) EXPECT_EQ(s, 12.5);
  const double expected_yaw[] = {0.0, M_PI / 2, M_PI, M_PI};  // the last keeps the last segment's
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_NEAR(t.poses[k].translation().x(), path.points[k].x(), 1e-12) << k;
    EXPECT_NEAR(t.poses[k].translation().y(), path.points[k].y(), 1e-12) << k;
    EXPECT_NEAR(t.poses[k].yaw, expected_yaw[k], 1e-12) << k;
  }
  EXPECT_EQ(t.toPath().points, path.points);
}

TEST(TrajectoryOfTest, AnEmptyPathIsTheEmptyTrajectoryAndOnePointFacesForward) {
  const core::Trajectory stop = trajectoryOf(core::Path{}, 3.0);
  EXPECT_TRUE(stop.empty());
  EXPECT_TRUE(stop.stamps_s.empty());
  core::Path one;
  one.points = {{2.0, -1.0}};
  const core::Trajectory t = trajectoryOf(one, 3.0);
  ASSERT_EQ(t.poses.size(), 1u);
  ASSERT_EQ(t.stamps_s.size(), 1u);
  EXPECT_EQ(t.poses[0].yaw, 0.0);
}

}  // namespace
}  // namespace orfield::pipeline
