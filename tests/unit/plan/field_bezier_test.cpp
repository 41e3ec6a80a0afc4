// Field-Bezier on hand-built fields: straight corridor, left turn, exact energy, budget, bad input.
#include <gtest/gtest.h>

#include <cmath>

#include "orfield/plan/field_bezier.hpp"
#include "orfield/plan/field_energy.hpp"
#include "orfield/plan/synthetic_fields.hpp"

namespace {

using orfield::core::GridGeometry;
using orfield::core::OrField;
using orfield::plan::FieldBezierParams;
using orfield::plugin::PlanRequest;
using orfield::plugin::PlanResult;
using orfield::plugin::PlanStatus;

const GridGeometry kGeometry = GridGeometry::centred(0.16, 400, 400);

PlanResult planOn(const OrField& field, FieldBezierParams params = {}) {
  PlanRequest request;
  request.field = &field;
  request.time_budget_ms = 1000.0;
  PlanResult result;
  EXPECT_TRUE(orfield::plan::planFieldBezier(request, params, &result).isOk());
  return result;
}

TEST(FieldBezier, FollowsAStraightCorridorStraight) {
  const OrField field = orfield::plan::straightCorridorField(kGeometry);
  const PlanResult result = planOn(field);
  ASSERT_FALSE(result.path.empty());
  EXPECT_EQ(result.debug.status, PlanStatus::kExactSolution);
  EXPECT_NEAR(result.path.points.back().x(), 20.0, 0.2);
  for (const auto& p : result.path.points) EXPECT_LT(std::abs(p.y()), 0.3);
  EXPECT_NEAR(result.path.points.front().norm(), 0.0, 1e-12);
  EXPECT_GT(result.debug.candidates.size(), 650u);
}

TEST(FieldBezier, TurnsLeftAtAJunction) {
  // Junction 8 m ahead, 4 m turn radius: the outgoing road runs along x = 12 m.
  const OrField field = orfield::plan::leftTurnField(kGeometry);
  const PlanResult result = planOn(field);
  ASSERT_FALSE(result.path.empty());
  const Eigen::Vector2d end = result.path.points.back();
  EXPECT_GT(end.y(), 8.0) << "ends on the outgoing road to the left";
  EXPECT_NEAR(end.x(), 12.0, 3.5 + 0.2) << "within the outgoing road's half width";
}

TEST(FieldBezier, ReportsTheEnergyOfTheReturnedPath) {
  const OrField field = orfield::plan::leftTurnField(kGeometry);
  const PlanResult result = planOn(field);
  const double again = orfield::plan::FieldEnergy(field).path(result.path);
  EXPECT_NEAR(result.debug.energy, again, 1e-9);
  // And it beats driving straight on through the junction.
  const orfield::core::Path straight{{{0.0, 0.0}, {20.0, 0.0}}};
  EXPECT_LT(result.debug.energy, orfield::plan::FieldEnergy(field).path(straight));
}

TEST(FieldBezier, UsesTheVehicleHeadingAsStartTangent) {
  const OrField field = orfield::plan::straightCorridorField(kGeometry);
  PlanRequest request;
  request.field = &field;
  request.start.yaw = 0.4;
  PlanResult with_heading, fixed;
  ASSERT_TRUE(orfield::plan::planFieldBezier(request, {}, &with_heading).isOk());
  FieldBezierParams reference;
  reference.use_start_heading = false;
  ASSERT_TRUE(orfield::plan::planFieldBezier(request, reference, &fixed).isOk());
  const Eigen::Vector2d first = with_heading.path.points[1] - with_heading.path.points[0];
  EXPECT_NEAR(std::atan2(first.y(), first.x()), 0.4, 0.1);
  const Eigen::Vector2d first_fixed = fixed.path.points[1] - fixed.path.points[0];
  EXPECT_NEAR(std::atan2(first_fixed.y(), first_fixed.x()), 0.0, 0.1);
}

TEST(FieldBezier, ATinyBudgetStillReturnsABestEffortPath) {
  const OrField field = orfield::plan::straightCorridorField(kGeometry);
  PlanRequest request;
  request.field = &field;
  request.time_budget_ms = 1e-6;
  PlanResult result;
  ASSERT_TRUE(orfield::plan::planFieldBezier(request, {}, &result).isOk());
  EXPECT_FALSE(result.path.empty());
  EXPECT_EQ(result.debug.status, PlanStatus::kApproximateSolution);
  EXPECT_LT(result.debug.iterations, 100);
}

TEST(FieldBezier, RejectsBadFieldsWithAStatus) {
  PlanRequest request;
  PlanResult result;
  EXPECT_FALSE(orfield::plan::planFieldBezier(request, {}, &result).isOk());
  EXPECT_EQ(result.debug.status, PlanStatus::kInvalidInput);
  OrField zero(kGeometry);
  request.field = &zero;
  EXPECT_FALSE(orfield::plan::planFieldBezier(request, {}, &result).isOk());
  OrField nan_field = orfield::plan::straightCorridorField(kGeometry);
  nan_field.at({10, 10}).x() = std::nanf("");
  request.field = &nan_field;
  EXPECT_FALSE(orfield::plan::planFieldBezier(request, {}, &result).isOk());
}

TEST(FieldBezier, ObstacleCostKeepsThePathOnTheFreeSpace) {
  // A field that pulls straight ahead everywhere, but the drivable road turns left.
  const OrField field = OrField::uniform(kGeometry, {1.f, 0.f});
  orfield::core::Observation obs;
  obs.free_space = orfield::plan::leftTurnFreeSpace(kGeometry);
  PlanRequest request;
  request.field = &field;
  request.observation = &obs;
  FieldBezierParams params;
  PlanResult plain, with_cost;
  ASSERT_TRUE(orfield::plan::planFieldBezier(request, params, &plain).isOk());
  params.obstacle_weight = 2.0;
  ASSERT_TRUE(orfield::plan::planFieldBezier(request, params, &with_cost).isOk());
  auto blocked = [&](const orfield::core::Path& path) {
    int n = 0;
    for (const auto& p : path.points) n += obs.free_space->at(kGeometry.cellOf(p)) == 0;
    return n;
  };
  EXPECT_LT(plain.path.points.back().y(), 2.0);
  EXPECT_GT(blocked(plain.path), 5) << "straight on leaves the road";
  EXPECT_GT(with_cost.path.points.back().y(), 6.0);
  EXPECT_LT(blocked(with_cost.path), blocked(plain.path)) << "the cost keeps it more on the road";
}

}  // namespace
