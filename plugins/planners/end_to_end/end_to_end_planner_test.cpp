// The end_to_end planner (En.) through the plugin host with an untrained model on the paper's
// grid: it returns the network's waypoints from the start pose, and bad input (no observation,
// no route window, a NaN BEV cell, a missing model, a field model) is a Status naming it.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "orfield/learn/field_model.hpp"
#include "orfield/learn/network_spec.hpp"
#include "planner_test_util.hpp"

namespace {

using orfield_planner_test::loadPlanner;

struct ModelDir {
  std::filesystem::path path = std::filesystem::temp_directory_path() /
                               ("end_to_end_" + std::to_string(std::random_device{}()));
  ModelDir() { std::filesystem::create_directories(path); }
  ~ModelDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

const auto kGrid = orfield::core::GridGeometry::centred(0.16, 400, 400);

orfield::core::Observation straightRoad() {
  orfield::core::Observation obs;
  obs.geometry = kGrid;
  obs.bev = orfield::core::Grid<std::array<float, 3>>(kGrid, {0.2f, 0.1f, 0.5f});
  obs.initial_field = orfield::core::OrField::uniform(kGrid, {1.f, 0.f});
  obs.distance_map = orfield::core::Grid<float>(kGrid, 0.5f);
  obs.route_window.points = {{-10, 0}, {30, 0}};
  return obs;
}

std::shared_ptr<orfield::plugin::Planner> untrainedPlanner(orfield::plugin::PluginHost& host,
                                                           const ModelDir& dir) {
  const auto weights = dir.path / "e2e.pt";
  EXPECT_TRUE(orfield::learn::writeUntrainedModel(orfield::learn::NetworkSpec::trajectory(), kGrid,
                                                  weights, 3)
                  .isOk());
  YAML::Node params;
  params["model"] = weights.string();
  return loadPlanner(host, PLANNER_PLUGIN_DIR, "end_to_end", params);
}

TEST(EndToEndPlugin, ReturnsTheNetworksWaypointsFromTheStartPose) {
  ModelDir dir;
  orfield::plugin::PluginHost host(orfield::log::makeLogger("test", spdlog::level::warn));
  auto planner = untrainedPlanner(host, dir);
  ASSERT_TRUE(planner);
  const orfield::core::Observation obs = straightRoad();
  orfield::plugin::PlanRequest request;
  request.observation = &obs;
  request.time_budget_ms = 1e5;  // always time for a forward pass, however busy the machine
  orfield::plugin::PlanResult at_origin;
  ASSERT_TRUE(planner->plan(request, &at_origin).isOk());
  ASSERT_EQ(at_origin.path.size(), 21u) << "the ego and 20 waypoints";
  EXPECT_EQ(at_origin.path.points.front(), Eigen::Vector2d::Zero());
  EXPECT_EQ(at_origin.debug.status, orfield::plugin::PlanStatus::kExactSolution);

  request.start = {1.0, 2.0, M_PI / 2};  // the same prediction, moved onto the start pose
  orfield::plugin::PlanResult moved;
  ASSERT_TRUE(planner->plan(request, &moved).isOk());
  ASSERT_EQ(moved.path.size(), 21u);
  for (std::size_t i = 0; i < moved.path.size(); ++i) {
    const Eigen::Vector2d p = at_origin.path.points[i];
    EXPECT_NEAR(moved.path.points[i].x(), 1.0 - p.y(), 1e-5);
    EXPECT_NEAR(moved.path.points[i].y(), 2.0 + p.x(), 1e-5);
  }
}

TEST(EndToEndPlugin, BadInputIsAStatus) {
  ModelDir dir;
  orfield::plugin::PluginHost host(orfield::log::makeLogger("test", spdlog::level::warn));
  auto planner = untrainedPlanner(host, dir);
  ASSERT_TRUE(planner);
  orfield::plugin::PlanRequest request;
  request.time_budget_ms = 1e5;
  orfield::plugin::PlanResult result;
  auto none = planner->plan(request, &result);
  EXPECT_NE(none.message().find("needs the observation"), std::string::npos) << none.message();
  EXPECT_EQ(result.debug.status, orfield::plugin::PlanStatus::kInvalidInput);

  orfield::core::Observation no_route = straightRoad();
  no_route.route_window.points.clear();
  request.observation = &no_route;
  EXPECT_NE(planner->plan(request, &result).message().find("no route window"), std::string::npos);

  orfield::core::Observation nan_bev = straightRoad();
  nan_bev.bev.at(10, 20)[0] = std::nanf("");
  request.observation = &nan_bev;
  const auto nan = planner->plan(request, &result);
  EXPECT_NE(nan.message().find("non-finite BEV intensity at cell (10, 20)"), std::string::npos)
      << nan.message();
}

TEST(EndToEndPlugin, ABudgetShorterThanAForwardPassFollowsTheRouteWindow) {
  ModelDir dir;
  orfield::plugin::PluginHost host(orfield::log::makeLogger("test", spdlog::level::warn));
  auto planner = untrainedPlanner(host, dir);
  ASSERT_TRUE(planner);
  const orfield::core::Observation obs = straightRoad();
  orfield::plugin::PlanRequest request;
  request.observation = &obs;
  request.time_budget_ms = 1e-6;
  orfield::plugin::PlanResult result;
  ASSERT_TRUE(planner->plan(request, &result).isOk());
  EXPECT_EQ(result.debug.status, orfield::plugin::PlanStatus::kApproximateSolution);
  EXPECT_NE(result.debug.note.find("followed the route window"), std::string::npos);
  ASSERT_EQ(result.path.size(), 2u) << "the ego, then the route point 30 m ahead";
  EXPECT_EQ(result.path.points.front(), Eigen::Vector2d::Zero());
  EXPECT_EQ(result.path.points.back(), Eigen::Vector2d(30, 0));
}

TEST(EndToEndPlugin, AMissingOrFieldModelIsAConfigureError) {
  ModelDir dir;
  orfield::plugin::PluginHost host(orfield::log::makeLogger("test", spdlog::level::warn));
  host.setSearchPaths({PLANNER_PLUGIN_DIR});
  ASSERT_TRUE(host.scan().isOk());
  auto info = host.find("end_to_end");
  ASSERT_TRUE(info);
  ASSERT_TRUE(orfield::learn::writeUntrainedModel(orfield::learn::NetworkSpec::lean(), kGrid,
                                                  dir.path / "field.pt", 1)
                  .isOk());
  for (const auto& [model, expected] :
       {std::pair<std::string, std::string>{(dir.path / "absent.pt").string(), "do not exist"},
        {(dir.path / "field.pt").string(), "not an end-to-end"}}) {
    orfield::plugin::PluginContext ctx;
    ctx.id = ctx.type = "end_to_end";
    ctx.params = info.value()->schema->defaults();
    ctx.params["model"] = model;
    ctx.logger = host.logger();
    auto planner = host.createPlanner("end_to_end", ctx);
    ASSERT_FALSE(planner) << model;
    EXPECT_NE(planner.status().message().find(expected), std::string::npos)
        << planner.status().message();
  }
}

}  // namespace
