// The field_rrt_star plugin, loaded through the plugin host: profiles, determinism, bad input.
#include <gtest/gtest.h>

#include "orfield/config/param_sets.hpp"
#include "orfield/plan/field_energy.hpp"
#include "orfield/plan/field_rrt_star.hpp"
#include "orfield/plan/synthetic_fields.hpp"
#include "planner_test_util.hpp"

namespace {

orfield::plugin::PlanResult planLeftTurn(orfield::plugin::Planner& planner, std::uint64_t seed) {
  static const auto field =
      orfield::plan::leftTurnField(orfield::core::GridGeometry::centred(0.16, 400, 400));
  orfield::plugin::PlanRequest request;
  request.field = &field;
  request.seed = seed;
  request.time_budget_ms = 5000.0;
  orfield::plugin::PlanResult result;
  EXPECT_TRUE(planner.plan(request, &result).isOk());
  EXPECT_NEAR(result.debug.energy, orfield::plan::FieldEnergy(field).path(result.path), 1e-6);
  return result;
}

TEST(FieldRrtStarPlugin, EveryProfilePlansALeftTurn) {
  for (const char* profile : {"paper_kitti", "paper_campus", "authors_code", "authors_exact"}) {
    orfield::plugin::PluginHost host(orfield::log::makeLogger("test", spdlog::level::warn));
    YAML::Node params;
    params["profile"] = profile;
    auto planner =
        orfield_planner_test::loadPlanner(host, PLANNER_PLUGIN_DIR, "field_rrt_star", params);
    ASSERT_TRUE(planner) << profile;
    const auto result = planLeftTurn(*planner, 1);
    EXPECT_EQ(result.debug.status, orfield::plugin::PlanStatus::kExactSolution) << profile;
    EXPECT_GT(result.path.points.back().y(), 8.0) << profile;
  }
}

TEST(FieldRrtStarPlugin, TheSameSeedGivesTheSamePath) {
  orfield::plugin::PluginHost host(orfield::log::makeLogger("test", spdlog::level::warn));
  auto planner = orfield_planner_test::loadPlanner(host, PLANNER_PLUGIN_DIR, "field_rrt_star");
  ASSERT_TRUE(planner);
  const auto a = planLeftTurn(*planner, 11), b = planLeftTurn(*planner, 11);
  ASSERT_EQ(a.path.size(), b.path.size());
  for (std::size_t i = 0; i < a.path.size(); ++i) EXPECT_EQ(a.path.points[i], b.path.points[i]);
}

TEST(FieldRrtStarPlugin, AuthorsExactSwitchesReachThePlanner) {
  orfield::plugin::PluginHost host(orfield::log::makeLogger("test", spdlog::level::warn));
  YAML::Node params;
  params["profile"] = "authors_exact";
  auto exact =
      orfield_planner_test::loadPlanner(host, PLANNER_PLUGIN_DIR, "field_rrt_star", params);
  params["exact_sampler"] = "seeded";
  auto seeded =
      orfield_planner_test::loadPlanner(host, PLANNER_PLUGIN_DIR, "field_rrt_star", params);
  ASSERT_TRUE(exact && seeded);
  const auto a = planLeftTurn(*exact, 1), b = planLeftTurn(*exact, 2);
  const auto c = planLeftTurn(*seeded, 1), d = planLeftTurn(*seeded, 2);
  EXPECT_EQ(a.path.points, b.path.points) << "std::srand(0) on every frame";
  EXPECT_NE(c.path.points, d.path.points) << "seeded: the frame's seed picks the sequence";
}

TEST(FieldRrtStarPlugin, ReportsANanFieldAsAStatus) {
  orfield::plugin::PluginHost host(orfield::log::makeLogger("test", spdlog::level::warn));
  auto planner = orfield_planner_test::loadPlanner(host, PLANNER_PLUGIN_DIR, "field_rrt_star");
  ASSERT_TRUE(planner);
  auto field = orfield::core::OrField::uniform(orfield::core::GridGeometry::centred(0.5, 50, 50),
                                               {1.f, 0.f});
  field.at({3, 3}).y() = std::nanf("");
  orfield::plugin::PlanRequest request;
  request.field = &field;
  orfield::plugin::PlanResult result;
  EXPECT_EQ(planner->plan(request, &result).code(), orfield::core::StatusCode::kInvalidArgument);
  EXPECT_EQ(result.debug.status, orfield::plugin::PlanStatus::kInvalidInput);
}

}  // namespace

// The schema's `sets` (what a run's config.yaml records) equal what configure runs.
TEST(FieldRrtStarPlugin, SchemaSetsAreTheProfiles) {
  orfield::plugin::PluginHost host(orfield::log::makeLogger("test", spdlog::level::warn));
  host.setSearchPaths({PLANNER_PLUGIN_DIR});
  ASSERT_TRUE(host.scan().isOk());
  auto info = host.find("field_rrt_star");
  ASSERT_TRUE(info.hasValue());
  auto sets = orfield::config::parseParamSets(info.value()->schema_yaml, *info.value()->schema,
                                              "field_rrt_star schema");
  ASSERT_TRUE(sets.hasValue()) << sets.status().message();
  const auto& profiles = sets->by_param.at("profile");
  for (const char* name : {"paper_kitti", "paper_campus", "authors_code"}) {
    const auto code = orfield::plan::fieldRrtStarProfile(name);
    ASSERT_TRUE(code.hasValue()) << name;
    const YAML::Node& set = profiles.at(name);
    EXPECT_DOUBLE_EQ(set["step_m"].as<double>(), code->step_m) << name;
    EXPECT_DOUBLE_EQ(set["neighbour_radius_m"].as<double>(), code->neighbour_radius_m) << name;
    EXPECT_DOUBLE_EQ(set["radius_m"].as<double>(), code->radius_m) << name;
    EXPECT_EQ(set["downsample"].as<bool>(), code->downsample) << name;
  }
  // authors_exact does not run the own tree: its keys are left out of the effective config.
  const YAML::Node& exact = profiles.at("authors_exact");
  for (const char* key : {"step_m", "neighbour_radius_m", "radius_m", "downsample"}) {
    ASSERT_TRUE(exact[key]) << key;
    EXPECT_TRUE(exact[key].IsNull()) << key;
  }
  EXPECT_FALSE(orfield::plan::fieldRrtStarProfile("authors_exact").hasValue());
}
