// Trajectory-level fusion on hand-computable drives: straight plans along a straight drive,
// two candidates of known variance, lateral offsets, a window of one, skipped plans, and the
// parameter checks.
#include "orfield/eval/fusion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <utility>

namespace orfield::eval {
namespace {

// A straight plan in the ego frame along the ego heading, offset sideways by `lateral` [m].
core::Path straightPlan(double length, double lateral = 0.0, double step = 1.0) {
  core::Path p;
  for (double s = 0.0; s <= length + 1e-9; s += step) p.points.emplace_back(s, lateral);
  return p;
}

PlanStep step(std::int64_t frame, double x, double y, double yaw, core::Path plan) {
  return {frame, core::Pose2{x, y, yaw}, std::move(plan)};
}

TEST(Fusion, StraightDriveWithStraightPlansGivesWaypointsTenMetresAhead) {
  std::vector<PlanStep> steps;
  for (int t = 0; t < 8; ++t) steps.push_back(step(100 + t, t, 0.0, 0.0, straightPlan(30.0)));
  const FusedTrajectory f = fuseTrajectory(steps, FusionParams{});
  ASSERT_EQ(f.waypoints_map.size(), 8u);
  ASSERT_EQ(f.frames.size(), 8u);
  EXPECT_EQ(f.skipped, 0);
  for (int t = 0; t < 8; ++t) {
    EXPECT_NEAR(f.waypoints_map.points[t].x(), t + 10.0, 1e-12) << "t = " << t;
    EXPECT_NEAR(f.waypoints_map.points[t].y(), 0.0, 1e-12) << "t = " << t;
    EXPECT_EQ(f.frames[t], 100 + t);
  }
}

TEST(Fusion, TwoCandidatesFuseToTheInverseVarianceWeightedMean) {
  // Step 0 at the origin plans along +x; step 1 at (2, 0), facing +y, plans along map +y.
  // d_01 = 2: candidate 0 = (12, 0), variance 1 + 0.5 * 12 = 7; candidate 1 = (2, 10), variance
  // 1 + 0.5 * 10 = 6. Mean = ((12, 0) / 7 + (2, 10) / 6) / (1/7 + 1/6) = (86, 70) / 13.
  FusionParams params;
  params.window_steps = 2;
  params.prior_variance_m2 = 1.0;
  params.variance_growth_m2_per_m = 0.5;
  const std::vector<PlanStep> steps = {step(0, 0.0, 0.0, 0.0, straightPlan(50.0)),
                                       step(1, 2.0, 0.0, M_PI / 2, straightPlan(50.0))};
  const FusedTrajectory f = fuseTrajectory(steps, params);
  ASSERT_EQ(f.waypoints_map.size(), 2u);
  EXPECT_NEAR(f.waypoints_map.points[0].x(), 10.0, 1e-12);  // step 0 alone
  EXPECT_NEAR(f.waypoints_map.points[0].y(), 0.0, 1e-12);
  EXPECT_NEAR(f.waypoints_map.points[1].x(), 86.0 / 13.0, 1e-9);
  EXPECT_NEAR(f.waypoints_map.points[1].y(), 70.0 / 13.0, 1e-9);
}

TEST(Fusion, LateralOffsetsFuseToTheVarianceWeightedOffset) {
  // Plan 0 is offset by +1 m, plan 1 by -1 m; the drive is 1 m along +x. Candidate 0 at arc
  // length 11: (11, +1), variance 0.25 + 0.05 * 11 = 0.8; candidate 1: (11, -1), variance 0.75.
  FusionParams params;
  params.window_steps = 2;
  const std::vector<PlanStep> steps = {step(0, 0.0, 0.0, 0.0, straightPlan(30.0, 1.0)),
                                       step(1, 1.0, 0.0, 0.0, straightPlan(30.0, -1.0))};
  const FusedTrajectory f = fuseTrajectory(steps, params);
  ASSERT_EQ(f.waypoints_map.size(), 2u);
  const double w0 = 1.0 / 0.8, w1 = 1.0 / 0.75;
  EXPECT_NEAR(f.waypoints_map.points[1].x(), 11.0, 1e-12);
  EXPECT_NEAR(f.waypoints_map.points[1].y(), (w0 - w1) / (w0 + w1), 1e-12);  // -1/31
  EXPECT_NEAR(f.waypoints_map.points[1].y(), -1.0 / 31.0, 1e-12);
}

TEST(Fusion, WindowOfOneReproducesTheCurrentPlansPoint) {
  FusionParams params;
  params.window_steps = 1;
  // A plan turning left: 5 m along the ego x, then along the ego y. At arc length 10 it is at
  // (5, 5) in the ego frame; the ego is at (3, 4) facing +y, so (5, 5) maps to (-2, 9).
  core::Path turn;
  turn.points = {{0.0, 0.0}, {5.0, 0.0}, {5.0, 20.0}};
  const std::vector<PlanStep> steps = {step(0, 0.0, 0.0, 0.0, straightPlan(30.0, 3.0)),
                                       step(1, 3.0, 4.0, M_PI / 2, turn)};
  const FusedTrajectory f = fuseTrajectory(steps, params);
  ASSERT_EQ(f.waypoints_map.size(), 2u);
  EXPECT_NEAR(f.waypoints_map.points[1].x(), -2.0, 1e-12);
  EXPECT_NEAR(f.waypoints_map.points[1].y(), 9.0, 1e-12);
}

TEST(Fusion, ShortPlansAreExtendedAlongTheirLastSegment) {
  FusionParams params;
  params.window_steps = 1;
  core::Path shortPlan;
  shortPlan.points = {{0.0, 0.0}, {2.0, 0.0}, {2.0, 0.0}, {4.0, 0.0}};  // a repeated point
  const FusedTrajectory f = fuseTrajectory({step(0, 1.0, 1.0, 0.0, shortPlan)}, params);
  ASSERT_EQ(f.waypoints_map.size(), 1u);
  EXPECT_NEAR(f.waypoints_map.points[0].x(), 11.0, 1e-12);
  EXPECT_NEAR(f.waypoints_map.points[0].y(), 1.0, 1e-12);
}

TEST(Fusion, EmptyAndDegeneratePlansAreSkippedAndCounted) {
  core::Path single;
  single.points = {{0.0, 0.0}};
  core::Path zero_length;
  zero_length.points = {{0.0, 0.0}, {0.0, 0.0}};
  const std::vector<PlanStep> steps = {step(0, 0.0, 0.0, 0.0, {}), step(1, 1.0, 0.0, 0.0, single),
                                       step(2, 2.0, 0.0, 0.0, zero_length),
                                       step(3, 3.0, 0.0, 0.0, straightPlan(30.0)),
                                       step(4, 4.0, 0.0, 0.0, {})};
  FusionParams one;
  one.window_steps = 1;
  const FusedTrajectory f1 = fuseTrajectory(steps, one);
  EXPECT_EQ(f1.skipped, 4);
  ASSERT_EQ(f1.frames.size(), 1u);
  EXPECT_EQ(f1.frames[0], 3);
  EXPECT_NEAR(f1.waypoints_map.points[0].x(), 13.0, 1e-12);

  // With a window of three, step 4 still has the candidate of step 3 (d = 1 m ahead of it).
  const FusedTrajectory f3 = fuseTrajectory(steps, FusionParams{});
  EXPECT_EQ(f3.skipped, 3);
  ASSERT_EQ(f3.frames.size(), 2u);
  EXPECT_EQ(f3.frames[1], 4);
  EXPECT_NEAR(f3.waypoints_map.points[1].x(), 14.0, 1e-12);
}

TEST(Fusion, NonFiniteEgoPoseAndPlanPointsAreSkipped) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  core::Path bad = straightPlan(30.0);
  bad.points[3].y() = nan;
  const std::vector<PlanStep> steps = {step(0, nan, 0.0, 0.0, straightPlan(30.0)),
                                       step(1, 1.0, 0.0, 0.0, bad)};
  const FusedTrajectory f = fuseTrajectory(steps, FusionParams{});
  EXPECT_EQ(f.skipped, 2);
  EXPECT_TRUE(f.waypoints_map.empty());
}

TEST(Fusion, InvalidParamsAreRejectedNamingTheKey) {
  FusionParams p;
  p.prior_variance_m2 = -1.0;
  core::Status s = p.validate();
  EXPECT_EQ(s.code(), core::StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find("prior_variance_m2"), std::string::npos) << s.message();

  p = {};
  p.variance_growth_m2_per_m = -0.1;
  s = p.validate();
  EXPECT_NE(s.message().find("variance_growth_m2_per_m"), std::string::npos) << s.message();

  p = {};
  p.window_steps = 0;
  s = p.validate();
  EXPECT_FALSE(s.isOk());
  EXPECT_NE(s.message().find("window_steps"), std::string::npos) << s.message();

  p = {};
  p.lookahead_m = 0.0;
  s = p.validate();
  EXPECT_NE(s.message().find("lookahead_m"), std::string::npos) << s.message();

  EXPECT_TRUE(FusionParams{}.validate().isOk());

  // fuseTrajectory with invalid parameters gives no waypoint, every step skipped.
  p = {};
  p.window_steps = 0;
  const FusedTrajectory f = fuseTrajectory({step(0, 0.0, 0.0, 0.0, straightPlan(30.0))}, p);
  EXPECT_TRUE(f.waypoints_map.empty());
  EXPECT_EQ(f.skipped, 1);
}

TEST(Fusion, FromYamlReadsKeysAndRejectsUnknownOnes) {
  auto p = FusionParams::fromYaml(YAML::Load(
      "{lookahead_m: 20, window_steps: 5, prior_variance_m2: 0.5, variance_growth_m2_per_m: 0}"));
  ASSERT_TRUE(p.hasValue()) << p.status().toString();
  EXPECT_EQ(p->lookahead_m, 20.0);
  EXPECT_EQ(p->window_steps, 5);
  EXPECT_EQ(p->prior_variance_m2, 0.5);
  EXPECT_EQ(p->variance_growth_m2_per_m, 0.0);

  auto defaults = FusionParams::fromYaml(YAML::Load("{window_steps: 2}"));
  ASSERT_TRUE(defaults.hasValue());
  EXPECT_EQ(defaults->lookahead_m, 10.0);
  EXPECT_EQ(defaults->window_steps, 2);

  auto unknown = FusionParams::fromYaml(YAML::Load("{lookahead_m: 10, windw_steps: 3}"));
  ASSERT_FALSE(unknown.hasValue());
  EXPECT_NE(unknown.status().message().find("windw_steps"), std::string::npos)
      << unknown.status().message();

  auto wrong_type = FusionParams::fromYaml(YAML::Load("{window_steps: three}"));
  ASSERT_FALSE(wrong_type.hasValue());
  EXPECT_NE(wrong_type.status().message().find("window_steps"), std::string::npos);

  auto invalid = FusionParams::fromYaml(YAML::Load("{prior_variance_m2: -2}"));
  ASSERT_FALSE(invalid.hasValue());
  EXPECT_NE(invalid.status().message().find("prior_variance_m2"), std::string::npos);

  EXPECT_FALSE(FusionParams::fromYaml(YAML::Load("[1, 2]")).hasValue());
}

}  // namespace
}  // namespace orfield::eval
