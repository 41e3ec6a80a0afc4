// The rrt_star plugin: the authors' Modular by default (drivable tree, node nearest the route
// end, one path for every seed) and OMPL's RRT* (reaches the local target through free space,
// deterministic for a seed, budget respected); missing route reported by both.
#include <gtest/gtest.h>

#include "orfield/plan/synthetic_fields.hpp"
#include "planner_test_util.hpp"

namespace {

const auto kGeometry = orfield::core::GridGeometry::centred(0.16, 400, 400);

orfield::core::Observation leftTurnObservation() {
  orfield::core::Observation obs;
  obs.geometry = kGeometry;
  obs.free_space = orfield::plan::leftTurnFreeSpace(kGeometry);
  obs.route_window.points = {{0.0, 0.0}, {8.0, 0.0}, {12.0, 4.0}, {12.0, 14.0}};
  return obs;
}

YAML::Node omplProfile() {
  YAML::Node params;
  params["profile"] = "ompl";
  return params;
}

TEST(RrtStarPlugin, AuthorsModularEndsNearTheRouteEndOnDrivableCells) {
  orfield::plugin::PluginHost host(orfield::log::makeLogger("test", spdlog::level::warn));
  auto planner = orfield_planner_test::loadPlanner(host, PLANNER_PLUGIN_DIR, "rrt_star");
  ASSERT_TRUE(planner);
  const auto obs = leftTurnObservation();
  orfield::plugin::PlanRequest request;
  request.observation = &obs;
  request.time_budget_ms = 5000.0;
  orfield::plugin::PlanResult a, b;
  ASSERT_TRUE(planner->plan(request, &a).isOk()) << a.debug.note;
  request.seed = 99;
  ASSERT_TRUE(planner->plan(request, &b).isOk()) << b.debug.note;
  ASSERT_GE(a.path.size(), 3u);
  EXPECT_EQ(a.path.points.front(), Eigen::Vector2d::Zero());
  EXPECT_LT((a.path.points.back() - Eigen::Vector2d(12.0, 14.0)).norm(), 2.0);
  ASSERT_EQ(a.path.size(), b.path.size()) << "std::srand(0) every call, as the authors";
  for (std::size_t i = 0; i < a.path.size(); ++i) EXPECT_EQ(a.path.points[i], b.path.points[i]);
}

TEST(RrtStarPlugin, OmplReachesTheLocalTargetThroughTheFreeSpace) {
  orfield::plugin::PluginHost host(orfield::log::makeLogger("test", spdlog::level::warn));
  auto planner =
      orfield_planner_test::loadPlanner(host, PLANNER_PLUGIN_DIR, "rrt_star", omplProfile());
  ASSERT_TRUE(planner);
  const auto obs = leftTurnObservation();
  orfield::plugin::PlanRequest request;
  request.observation = &obs;
  request.time_budget_ms = 2000.0;
  orfield::plugin::PlanResult result;
  ASSERT_TRUE(planner->plan(request, &result).isOk()) << result.debug.note;
  EXPECT_EQ(result.debug.status, orfield::plugin::PlanStatus::kExactSolution);
  ASSERT_GE(result.path.size(), 2u);
  EXPECT_EQ(result.path.points.front(), Eigen::Vector2d::Zero());
  EXPECT_LT((result.path.points.back() - Eigen::Vector2d(12.0, 14.0)).norm(), 1.0 + 1e-9);
  for (const auto& p : result.path.points) {
    EXPECT_EQ(obs.free_space->at(kGeometry.cellOf(p)), 1) << p.transpose();
  }
  EXPECT_TRUE(std::isnan(result.debug.energy)) << "no field given";
}

TEST(RrtStarPlugin, OmplTheSameSeedGivesTheSamePath) {
  orfield::plugin::PluginHost host(orfield::log::makeLogger("test", spdlog::level::warn));
  auto planner =
      orfield_planner_test::loadPlanner(host, PLANNER_PLUGIN_DIR, "rrt_star", omplProfile());
  ASSERT_TRUE(planner);
  const auto obs = leftTurnObservation();
  orfield::plugin::PlanRequest request;
  request.observation = &obs;
  request.time_budget_ms = 5000.0;
  request.seed = 5;
  orfield::plugin::PlanResult a, b;
  ASSERT_TRUE(planner->plan(request, &a).isOk());
  ASSERT_TRUE(planner->plan(request, &b).isOk());
  ASSERT_EQ(a.path.size(), b.path.size());
  for (std::size_t i = 0; i < a.path.size(); ++i) EXPECT_EQ(a.path.points[i], b.path.points[i]);
}

TEST(RrtStarPlugin, BothProfilesRespectTheTimeBudget) {
  for (const char* profile : {"ompl", "authors_exact"}) {
    orfield::plugin::PluginHost host(orfield::log::makeLogger("test", spdlog::level::warn));
    YAML::Node params;
    params["iterations"] = 1000000;
    params["profile"] = profile;
    auto planner = orfield_planner_test::loadPlanner(host, PLANNER_PLUGIN_DIR, "rrt_star", params);
    ASSERT_TRUE(planner) << profile;
    const auto obs = leftTurnObservation();
    orfield::plugin::PlanRequest request;
    request.observation = &obs;
    request.time_budget_ms = 30.0;
    orfield::plugin::PlanResult result;
    ASSERT_TRUE(planner->plan(request, &result).isOk());
    EXPECT_LT(result.debug.iterations, 1000000) << profile;
  }
}

// OMPL finds nothing in 1 us: the plan is still a best-effort path, the start and the part of
// the straight line to the target that stays drivable (issue 16 item 10).
TEST(RrtStarPlugin, OmplWithATinyBudgetGivesTheStraightLineItCanValidate) {
  orfield::plugin::PluginHost host(orfield::log::makeLogger("test", spdlog::level::warn));
  auto planner =
      orfield_planner_test::loadPlanner(host, PLANNER_PLUGIN_DIR, "rrt_star", omplProfile());
  ASSERT_TRUE(planner);
  const auto obs = leftTurnObservation();
  orfield::plugin::PlanRequest request;
  request.observation = &obs;
  request.time_budget_ms = 1e-3;
  orfield::plugin::PlanResult result;
  ASSERT_TRUE(planner->plan(request, &result).isOk()) << result.debug.note;
  ASSERT_FALSE(result.path.empty()) << result.debug.note;
  EXPECT_EQ(result.path.points.front(), Eigen::Vector2d::Zero());
  for (const auto& p : result.path.points) {
    EXPECT_EQ(obs.free_space->at(kGeometry.cellOf(p)), 1) << p.transpose();
  }
  if (result.path.size() == 2) {
    const Eigen::Vector2d d = result.path.points[1].normalized();
    EXPECT_NEAR(d.dot(Eigen::Vector2d(12.0, 14.0).normalized()), 1.0, 1e-9) << "towards the target";
  }
}

TEST(RrtStarPlugin, WithoutARouteWindowItSaysSo) {
  for (const char* profile : {"ompl", "authors_exact"}) {
    orfield::plugin::PluginHost host(orfield::log::makeLogger("test", spdlog::level::warn));
    YAML::Node params;
    params["profile"] = profile;
    auto planner = orfield_planner_test::loadPlanner(host, PLANNER_PLUGIN_DIR, "rrt_star", params);
    ASSERT_TRUE(planner) << profile;
    orfield::core::Observation obs;
    orfield::plugin::PlanRequest request;
    request.observation = &obs;
    orfield::plugin::PlanResult result;
    const auto st = planner->plan(request, &result);
    EXPECT_EQ(st.code(), orfield::core::StatusCode::kInvalidArgument);
    EXPECT_NE(st.message().find("route"), std::string::npos) << profile << ": " << st.message();
    EXPECT_EQ(result.debug.status, orfield::plugin::PlanStatus::kInvalidInput) << profile;
  }
}

}  // namespace
