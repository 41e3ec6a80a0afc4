// The ceres_smoothed plugin around field_bezier and field_rrt_star: lower energy + curvature cost
// than its base or the base path back with a note; a missing base is a configure error.
#include <gtest/gtest.h>

#include "orfield/plan/field_energy.hpp"
#include "orfield/plan/field_filters.hpp"
#include "orfield/plan/synthetic_fields.hpp"
#include "planner_test_util.hpp"

namespace {

using orfield_planner_test::loadPlanner;

std::shared_ptr<orfield::plugin::Planner> loadSmoothed(orfield::plugin::PluginHost& host,
                                                       const std::string& base_type) {
  YAML::Node params;
  params["base"] = "B";
  orfield::plugin::PluginContext ctx;
  ctx.planner = [&host, base_type](const std::string& id)
      -> orfield::core::Expected<std::shared_ptr<orfield::plugin::Planner>> {
    if (id != "B") return orfield::core::notFound("no planner '" + id + "'");
    orfield::plugin::PluginContext c;
    auto info = host.find(base_type);
    if (!info) return info.status();
    c.id = id;
    c.type = base_type;
    c.params = info.value()->schema->defaults();
    c.logger = host.logger();
    return host.createPlanner(base_type, c);
  };
  return loadPlanner(host, PLANNER_PLUGIN_DIR, "ceres_smoothed", params, ctx);
}

TEST(CeresSmoothedPlugin, LowersEnergyPlusCurvatureOrReturnsTheBasePath) {
  const auto g = orfield::core::GridGeometry::centred(0.16, 400, 400);
  const auto field = *orfield::plan::uniformFilter(orfield::plan::leftTurnField(g), 15);
  for (const char* base : {"field_bezier", "field_rrt_star"}) {
    orfield::plugin::PluginHost host(orfield::log::makeLogger("test", spdlog::level::warn));
    auto smoothed = loadSmoothed(host, base);
    ASSERT_TRUE(smoothed) << base;
    orfield::plugin::PlanRequest request;
    request.field = &field;
    request.time_budget_ms = 2000.0;
    orfield::plugin::PlanResult result;
    ASSERT_TRUE(smoothed->plan(request, &result).isOk()) << base;
    ASSERT_GE(result.path.size(), 2u);
    EXPECT_EQ(result.path.points.front(), Eigen::Vector2d::Zero()) << "start fixed";
    EXPECT_NEAR(result.debug.energy, orfield::plan::FieldEnergy(field).path(result.path), 1e-6);
    const bool improved = result.debug.note.find("->") != std::string::npos;
    const bool fell_back = result.debug.note.find("fell back") != std::string::npos;
    EXPECT_TRUE(improved || fell_back) << result.debug.note;
    const Eigen::Vector2d end = result.path.points.back();
    EXPECT_GT(end.y(), 8.0) << base << ": turned left";
    EXPECT_NEAR(end.x(), 12.0, 4.0) << base << ": on the outgoing road (x = 12 m)";
  }
}

TEST(CeresSmoothedPlugin, AnUnknownBaseIsAConfigureError) {
  orfield::plugin::PluginHost host(orfield::log::makeLogger("test", spdlog::level::warn));
  host.setSearchPaths({PLANNER_PLUGIN_DIR});
  ASSERT_TRUE(host.scan().isOk());
  auto info = host.find("ceres_smoothed");
  ASSERT_TRUE(info.hasValue());
  orfield::plugin::PluginContext ctx;
  ctx.id = "Smooth";
  ctx.params = info.value()->schema->defaults();
  ctx.params["base"] = "Nope";
  ctx.planner = [](const std::string& id)
      -> orfield::core::Expected<std::shared_ptr<orfield::plugin::Planner>> {
    return orfield::core::notFound("no planner '" + id + "' in the experiment");
  };
  auto planner = host.createPlanner("ceres_smoothed", ctx);
  ASSERT_FALSE(planner.hasValue());
  EXPECT_NE(planner.status().message().find("Nope"), std::string::npos)
      << planner.status().message();
}

}  // namespace
