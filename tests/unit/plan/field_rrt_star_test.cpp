// Field-RRT* on hand-built fields: straight corridor, left turn, exact energy, determinism,
// budget, profiles and bad input.
#include <gtest/gtest.h>

#include <cmath>

#include "orfield/pipeline/tools/plugin_check.hpp"
#include "orfield/plan/field_energy.hpp"
#include "orfield/plan/field_rrt_star.hpp"
#include "orfield/plan/synthetic_fields.hpp"

namespace {

using orfield::core::GridGeometry;
using orfield::core::OrField;
using orfield::plan::FieldRrtStarParams;
using orfield::plugin::PlanRequest;
using orfield::plugin::PlanResult;
using orfield::plugin::PlanStatus;

const GridGeometry kGeometry = GridGeometry::centred(0.16, 400, 400);

PlanResult planOn(const OrField& field, FieldRrtStarParams params = {}, std::uint64_t seed = 7) {
  PlanRequest request;
  request.field = &field;
  request.time_budget_ms = 5000.0;
  request.seed = seed;
  PlanResult result;
  EXPECT_TRUE(orfield::plan::planFieldRrtStar(request, params, &result).isOk());
  return result;
}

TEST(FieldRrtStar, FollowsAStraightCorridorStraight) {
  const OrField field = orfield::plan::straightCorridorField(kGeometry);
  const PlanResult result = planOn(field);
  ASSERT_GE(result.path.size(), 2u);
  EXPECT_EQ(result.debug.status, PlanStatus::kExactSolution);
  EXPECT_EQ(result.debug.iterations, 1000);
  EXPECT_NEAR(result.path.points.back().x(), 20.0, 0.5);
  EXPECT_LT(std::abs(result.path.points.back().y()), 2.5) << "ends near the centre line";
  for (const auto& p : result.path.points) EXPECT_LT(std::abs(p.y()), 3.5) << "on the road";
  EXPECT_EQ(result.path.points.front(), Eigen::Vector2d::Zero());
  EXPECT_GT(result.debug.tree.size(), 500u);
}

TEST(FieldRrtStar, TurnsLeftAtAJunction) {
  const OrField field = orfield::plan::leftTurnField(kGeometry);  // outgoing road at x = 12 m
  for (const char* profile : {"paper_kitti", "authors_code"}) {
    auto params = orfield::plan::fieldRrtStarProfile(profile);
    ASSERT_TRUE(params.hasValue());
    const PlanResult result = planOn(field, *params);
    ASSERT_GE(result.path.size(), 2u) << profile;
    const Eigen::Vector2d end = result.path.points.back();
    EXPECT_GT(end.y(), end.x()) << profile << ": bears more than 45 deg left";
    EXPECT_NEAR(end.x(), 12.0, 3.5 + 0.5) << profile << ": on the outgoing road (+0.5 m)";
  }
}

TEST(FieldRrtStar, ReportsTheEnergyOfTheReturnedPath) {
  const OrField field = orfield::plan::leftTurnField(kGeometry);
  for (bool downsample : {false, true}) {
    FieldRrtStarParams params;
    params.downsample = downsample;
    const PlanResult result = planOn(field, params);
    EXPECT_NEAR(result.debug.energy, orfield::plan::FieldEnergy(field).path(result.path), 1e-6)
        << "downsample " << downsample;
  }
}

TEST(FieldRrtStar, TheSameSeedGivesTheSamePath) {
  const OrField field = orfield::plan::leftTurnField(kGeometry);
  const PlanResult a = planOn(field, {}, 3), b = planOn(field, {}, 3), c = planOn(field, {}, 4);
  ASSERT_EQ(a.path.size(), b.path.size());
  for (std::size_t i = 0; i < a.path.size(); ++i) EXPECT_EQ(a.path.points[i], b.path.points[i]);
  EXPECT_EQ(a.debug.energy, b.debug.energy);
  EXPECT_NE(a.path.points[1], c.path.points[1]) << "another seed samples another tree";
}

TEST(FieldRrtStar, RespectsTheTimeBudget) {
  const OrField field = orfield::plan::leftTurnField(kGeometry);
  FieldRrtStarParams params;
  params.iterations = 1000000;
  PlanRequest request;
  request.field = &field;
  request.time_budget_ms = 20.0;
  PlanResult result;
  orfield::core::Status status;
  const double ms = orfield::pipeline::budgetMs(
      [&] { status = orfield::plan::planFieldRrtStar(request, params, &result); });
  ASSERT_TRUE(status.isOk());
  EXPECT_LT(ms, 20.0 + 15.0);
  EXPECT_LT(result.debug.iterations, 1000000);
  EXPECT_EQ(result.debug.status, PlanStatus::kApproximateSolution);
  EXPECT_FALSE(result.path.empty());
}

// Any budget, any profile: the planner returns within the budget plus one check interval and
// with a path (at worst straight ahead along the heading), also facing away from every target
// the first checks reach (issue 16 items 1 and 10).
TEST(FieldRrtStar, ATinyBudgetReturnsABestEffortPathForEveryProfile) {
  const OrField field = orfield::plan::leftTurnField(kGeometry);
  for (const char* profile : {"paper_kitti", "paper_campus", "authors_code"}) {
    for (const double yaw : {0.0, M_PI}) {
      auto params = orfield::plan::fieldRrtStarProfile(profile);
      ASSERT_TRUE(params.hasValue());
      params->iterations = 1000000;
      params->root_cone_deg = 10.0;
      PlanRequest request;
      request.field = &field;
      request.start.yaw = yaw;
      request.time_budget_ms = 1e-3;
      PlanResult result;
      orfield::core::Status status;
      const double ms = orfield::pipeline::budgetMs(
          [&] { status = orfield::plan::planFieldRrtStar(request, *params, &result); });
      ASSERT_TRUE(status.isOk()) << profile;
      EXPECT_LT(ms, 50.0) << profile;
      EXPECT_LT(result.debug.iterations, 100) << profile;
      ASSERT_GE(result.path.size(), 2u) << profile << " yaw " << yaw << ": " << result.debug.note;
      EXPECT_EQ(result.path.points.front(), Eigen::Vector2d::Zero());
      EXPECT_NEAR(result.debug.energy, orfield::plan::FieldEnergy(field).path(result.path), 1e-9);
    }
  }
}

TEST(FieldRrtStar, FirstEdgeStaysWithinTheHeadingCone) {
  const OrField field = orfield::plan::straightCorridorField(kGeometry);
  PlanRequest request;
  request.field = &field;
  request.start.yaw = M_PI / 2;  // facing left, across the corridor
  FieldRrtStarParams params;
  params.root_cone_deg = 30.0;
  PlanResult result;
  ASSERT_TRUE(orfield::plan::planFieldRrtStar(request, params, &result).isOk());
  ASSERT_GE(result.path.size(), 2u);
  const Eigen::Vector2d first = result.path.points[1] - result.path.points[0];
  EXPECT_GT(first.normalized().y(), std::cos(30.0 * M_PI / 180.0) - 1e-9);
}

TEST(FieldRrtStar, UnknownProfilesAndBadParametersAreNamed) {
  const auto p = orfield::plan::fieldRrtStarProfile("fast");
  ASSERT_FALSE(p.hasValue());
  EXPECT_NE(p.status().message().find("fast"), std::string::npos);
  FieldRrtStarParams params;
  params.step_m = -1.0;
  EXPECT_NE(params.validate().message().find("step_m"), std::string::npos);
}

TEST(FieldRrtStar, RejectsBadFieldsWithAStatus) {
  PlanRequest request;
  PlanResult result;
  EXPECT_FALSE(orfield::plan::planFieldRrtStar(request, {}, &result).isOk());
  OrField empty;
  request.field = &empty;
  EXPECT_FALSE(orfield::plan::planFieldRrtStar(request, {}, &result).isOk());
  EXPECT_EQ(result.debug.status, PlanStatus::kInvalidInput);
}

}  // namespace
