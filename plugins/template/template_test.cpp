// Behaviour of the template planner, loaded through the plugin host like any other plugin.
#include <gtest/gtest.h>

#include "orfield/log/logging.hpp"
#include "orfield/plan/field_energy.hpp"
#include "orfield/plugin/plugin_host.hpp"

namespace {

std::shared_ptr<orfield::plugin::Planner> loadTemplate(orfield::plugin::PluginHost& host,
                                                       YAML::Node params = {}) {
  host.setSearchPaths({TEMPLATE_PLUGIN_DIR});
  EXPECT_TRUE(host.scan().isOk());
  orfield::plugin::PluginContext ctx;
  auto info = host.find("template");
  EXPECT_TRUE(info.hasValue()) << info.status().message();
  if (!info) return nullptr;
  YAML::Node merged = info.value()->schema->defaults();
  for (const auto& kv : params) merged[kv.first.as<std::string>()] = kv.second;
  ctx.params = merged;
  auto planner = host.createPlanner("template", ctx);
  EXPECT_TRUE(planner.hasValue()) << planner.status().message();
  return planner ? planner.value() : nullptr;
}

TEST(TemplatePlanner, DrivesStraightAlongTheStartHeading) {
  orfield::plugin::PluginHost host(orfield::log::makeLogger("test", spdlog::level::warn));
  YAML::Node params;
  params["length_m"] = 10.0;
  params["step_m"] = 1.0;
  auto planner = loadTemplate(host, params);
  ASSERT_TRUE(planner);
  orfield::plugin::PlanRequest request;
  request.start = {1.0, 2.0, M_PI / 2};  // facing +y
  orfield::plugin::PlanResult result;
  ASSERT_TRUE(planner->plan(request, &result).isOk());
  ASSERT_EQ(result.path.size(), 11u);
  EXPECT_NEAR(result.path.points.back().x(), 1.0, 1e-9);
  EXPECT_NEAR(result.path.points.back().y(), 12.0, 1e-9);
  EXPECT_NEAR(result.path.lengthM(), 10.0, 1e-9);
  EXPECT_EQ(result.debug.status, orfield::plugin::PlanStatus::kExactSolution);
}

TEST(TemplatePlanner, ReportsTheFieldEnergyOfItsPath) {
  orfield::plugin::PluginHost host(orfield::log::makeLogger("test", spdlog::level::warn));
  auto planner = loadTemplate(host);
  ASSERT_TRUE(planner);
  const auto grid = orfield::core::GridGeometry::centred(0.16, 400, 400);
  const auto along = orfield::core::OrField::uniform(grid, {1.f, 0.f});
  const auto across = orfield::core::OrField::uniform(grid, {0.f, 1.f});
  orfield::plugin::PlanRequest request;
  orfield::plugin::PlanResult a, b;
  request.field = &along;
  ASSERT_TRUE(planner->plan(request, &a).isOk());
  request.field = &across;
  ASSERT_TRUE(planner->plan(request, &b).isOk());
  EXPECT_NEAR(a.debug.energy, orfield::plan::FieldEnergy(along).path(a.path), 1e-9);
  EXPECT_NEAR(b.debug.energy, orfield::plan::FieldEnergy(across).path(b.path), 1e-9);
  EXPECT_LT(a.debug.energy, b.debug.energy) << "a path along the field costs less than across it";
}

TEST(TemplatePlanner, RejectsANonFiniteStart) {
  orfield::plugin::PluginHost host(orfield::log::makeLogger("test", spdlog::level::warn));
  auto planner = loadTemplate(host);
  ASSERT_TRUE(planner);
  orfield::plugin::PlanRequest request;
  request.start.x = std::nan("");
  orfield::plugin::PlanResult result;
  const auto status = planner->plan(request, &result);
  EXPECT_EQ(status.code(), orfield::core::StatusCode::kInvalidArgument);
  EXPECT_EQ(result.debug.status, orfield::plugin::PlanStatus::kInvalidStart);
}

}  // namespace
