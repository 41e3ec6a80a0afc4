// The field_bezier plugin, loaded through the plugin host from its schema defaults.
#include <gtest/gtest.h>

#include "orfield/plan/field_energy.hpp"
#include "orfield/plan/synthetic_fields.hpp"
#include "planner_test_util.hpp"

namespace {

TEST(FieldBezierPlugin, PlansALeftTurnFromItsDefaults) {
  orfield::plugin::PluginHost host(orfield::log::makeLogger("test", spdlog::level::warn));
  auto planner = orfield_planner_test::loadPlanner(host, PLANNER_PLUGIN_DIR, "field_bezier");
  ASSERT_TRUE(planner);
  const auto g = orfield::core::GridGeometry::centred(0.16, 400, 400);
  const auto field = orfield::plan::leftTurnField(g);
  orfield::plugin::PlanRequest request;
  request.field = &field;
  orfield::plugin::PlanResult result;
  ASSERT_TRUE(planner->plan(request, &result).isOk());
  EXPECT_EQ(result.debug.status, orfield::plugin::PlanStatus::kExactSolution);
  EXPECT_GT(result.path.points.back().y(), 8.0);
  EXPECT_NEAR(result.debug.energy, orfield::plan::FieldEnergy(field).path(result.path), 1e-9);
}

TEST(FieldBezierPlugin, ReportsABadFieldAsAStatus) {
  orfield::plugin::PluginHost host(orfield::log::makeLogger("test", spdlog::level::warn));
  auto planner = orfield_planner_test::loadPlanner(host, PLANNER_PLUGIN_DIR, "field_bezier");
  ASSERT_TRUE(planner);
  orfield::core::OrField empty;
  orfield::plugin::PlanRequest request;
  request.field = &empty;
  orfield::plugin::PlanResult result;
  const auto st = planner->plan(request, &result);
  EXPECT_EQ(st.code(), orfield::core::StatusCode::kInvalidArgument);
  EXPECT_EQ(result.debug.status, orfield::plugin::PlanStatus::kInvalidInput);
}

}  // namespace
