// The authors' RRT* (profile authors_exact, and the Modular baseline): glibc's sequence, one path
// for every frame, corridor and junction behaviour, the sparse node list, the Modular mode's
// drivable tree and route-end goal, bad input.
#include "orfield/plan/authors_rrt.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "orfield/pipeline/tools/plugin_check.hpp"
#include "orfield/plan/field_energy.hpp"
#include "orfield/plan/field_filters.hpp"
#include "orfield/plan/glibc_rand.hpp"
#include "orfield/plan/synthetic_fields.hpp"

namespace {

using orfield::core::GridGeometry;
using orfield::core::OrField;
using orfield::plan::AuthorsRrtParams;
using orfield::plugin::PlanRequest;
using orfield::plugin::PlanResult;
using orfield::plugin::PlanStatus;

const GridGeometry kGeometry = GridGeometry::centred(0.16, 400, 400);

PlanResult planOn(const OrField* field, const orfield::core::Observation* obs,
                  AuthorsRrtParams params = {}, std::uint64_t seed = 7) {
  PlanRequest request;
  request.field = field;
  request.observation = obs;
  request.time_budget_ms = 10000.0;
  request.seed = seed;
  PlanResult result;
  const auto st = orfield::plan::planAuthorsRrt(request, params, &result);
  EXPECT_TRUE(st.isOk()) << st.message();
  return result;
}

#ifdef __GLIBC__
TEST(GlibcRand, ReplaysStdRandAfterSrand0) {
  std::srand(0);
  orfield::plan::GlibcRand rand;
  for (int i = 0; i < 2000; ++i) ASSERT_EQ(rand(), std::rand()) << "draw " << i;
  std::srand(12345);
  orfield::plan::GlibcRand other(12345);
  for (int i = 0; i < 100; ++i) ASSERT_EQ(other(), std::rand()) << "seed 12345, draw " << i;
}
#endif

TEST(GlibcRand, FirstDrawsAreGlibcsPublishedSequence) {
  orfield::plan::GlibcRand rand(1);
  EXPECT_EQ(rand(), 1804289383);
  EXPECT_EQ(rand(), 846930886);
  EXPECT_EQ(rand(), 1681692777);
}

TEST(AuthorsRrt, FollowsAStraightCorridorStraight) {
  const OrField field = orfield::plan::straightCorridorField(kGeometry);
  const PlanResult result = planOn(&field, nullptr);
  ASSERT_GE(result.path.size(), 3u);
  EXPECT_EQ(result.debug.status, PlanStatus::kExactSolution);
  EXPECT_EQ(result.debug.iterations, 1000);
  EXPECT_EQ(result.path.points.front(), Eigen::Vector2d::Zero());
  const Eigen::Vector2d end = result.path.points.back();
  EXPECT_NEAR(end.norm(), 62 * 0.32, 0.5) << "ends on the 62-cell circle";
  EXPECT_GT(end.x(), 18.0);
  for (const auto& p : result.path.points) EXPECT_LT(std::abs(p.y()), 3.5) << "on the road";
}

TEST(AuthorsRrt, TurnsLeftAtAJunction) {
  const OrField field = orfield::plan::leftTurnField(kGeometry);  // outgoing road at x = 12 m
  const PlanResult result = planOn(&field, nullptr);
  ASSERT_GE(result.path.size(), 3u);
  const Eigen::Vector2d end = result.path.points.back();
  EXPECT_GT(end.y(), end.x()) << "bears more than 45 deg left";
  EXPECT_NEAR(end.x(), 12.0, 3.5 + 0.5) << "on the outgoing road (+0.5 m)";
}

TEST(AuthorsRrt, EveryFrameSeesTheSameSequenceUnlessSeeded) {
  const OrField field = orfield::plan::leftTurnField(kGeometry);
  const PlanResult a = planOn(&field, nullptr, {}, 1), b = planOn(&field, nullptr, {}, 2);
  ASSERT_EQ(a.path.size(), b.path.size());
  for (std::size_t i = 0; i < a.path.size(); ++i) EXPECT_EQ(a.path.points[i], b.path.points[i]);
  AuthorsRrtParams seeded;
  seeded.sampler = AuthorsRrtParams::Sampler::kSeeded;
  const PlanResult c = planOn(&field, nullptr, seeded, 1), d = planOn(&field, nullptr, seeded, 2);
  EXPECT_NE(c.debug.tree.front().points.back(), d.debug.tree.front().points.back())
      << "another seed, another first node";
}

TEST(AuthorsRrt, ReturnsTheSparseNodeListWithItsEnergy) {
  const OrField field = orfield::plan::leftTurnField(kGeometry);
  const PlanResult result = planOn(&field, nullptr);
  ASSERT_GE(result.path.size(), 3u);
  // Steer step 0.05 * 124 cells, rewired edges up to the neighbour radius 0.1 * 124 cells.
  for (std::size_t i = 1; i + 1 < result.path.size(); ++i) {
    const double gap = (result.path.points[i] - result.path.points[i - 1]).norm();
    EXPECT_GT(gap, 0.0);
    EXPECT_LE(gap, 0.1 * 124 * 0.32 + 1e-9) << "edge " << i;
  }
  EXPECT_NEAR(result.debug.energy, orfield::plan::FieldEnergy(field).path(result.path), 1e-9);
}

TEST(AuthorsRrt, EachSwitchKeepsAValidPlan) {
  const OrField field = orfield::plan::leftTurnField(kGeometry);
  AuthorsRrtParams base;
  std::vector<AuthorsRrtParams> variants(6, base);
  variants[0].sampler = AuthorsRrtParams::Sampler::kSeeded;
  variants[1].same_cell_bonus = false;
  variants[2].edge_cells = AuthorsRrtParams::EdgeCells::kExact;
  variants[3].targets_join_tree = false;
  variants[4].root_cone_deg = 90.0;
  variants[5].downsample = false;
  for (std::size_t v = 0; v < variants.size(); ++v) {
    const PlanResult result = planOn(&field, nullptr, variants[v]);
    ASSERT_GE(result.path.size(), 2u) << "variant " << v;
    const Eigen::Vector2d end = result.path.points.back();
    EXPECT_GT(end.y(), end.x()) << "variant " << v << " turns left";
  }
}

TEST(AuthorsRrt, RootConeKeepsTheFirstEdgesAhead) {
  const OrField field = orfield::plan::leftTurnField(kGeometry);
  AuthorsRrtParams params;
  params.root_cone_deg = 30.0;
  const PlanResult result = planOn(&field, nullptr, params);
  for (const auto& edge : result.debug.tree) {
    if (edge.points.front() != Eigen::Vector2d::Zero()) continue;
    const Eigen::Vector2d d = edge.points.back();
    EXPECT_LE(std::atan2(std::abs(d.y()), d.x()), 30.0 * M_PI / 180.0 + 1e-9) << d.transpose();
  }
}

TEST(AuthorsRrt, ModularStaysOnDrivableCellsAndEndsNearTheRouteEnd) {
  orfield::core::Observation obs;
  obs.geometry = kGeometry;
  obs.free_space = orfield::plan::leftTurnFreeSpace(kGeometry);
  obs.route_window.points = {{0.0, 0.0}, {8.0, 0.0}, {12.0, 4.0}, {12.0, 14.0}};
  const PlanResult result = planOn(nullptr, &obs, orfield::plan::authorsModularParams());
  ASSERT_GE(result.path.size(), 3u) << result.debug.note;
  EXPECT_LT((result.path.points.back() - Eigen::Vector2d(12.0, 14.0)).norm(), 2.0);
  const auto coarse = orfield::plan::downsampleFreeSpace2(*obs.free_space);
  for (const auto& p : result.path.points) {
    EXPECT_EQ(coarse.at(coarse.geometry().cellOf(p)), 1) << p.transpose();
  }
  EXPECT_TRUE(std::isnan(result.debug.energy)) << "no field given";
}

TEST(AuthorsRrt, ModularWithoutFreeSpaceSaysItSearchedEverywhere) {
  orfield::core::Observation obs;
  obs.geometry = kGeometry;
  obs.route_window.points = {{0.0, 0.0}, {10.0, 0.0}};
  const PlanResult result = planOn(nullptr, &obs, orfield::plan::authorsModularParams());
  ASSERT_GE(result.path.size(), 2u);
  EXPECT_NE(result.debug.note.find("searched everywhere"), std::string::npos) << result.debug.note;
  EXPECT_LT((result.path.points.back() - Eigen::Vector2d(10.0, 0.0)).norm(), 1.0);
}

// Any budget: the authors' planner (Field-RRT* and Modular) returns at once with a path, at
// worst the start and the straight line ahead it can validate (issue 16 items 1 and 10).
TEST(AuthorsRrt, ATinyBudgetReturnsABestEffortPath) {
  const OrField field = orfield::plan::leftTurnField(kGeometry);
  orfield::core::Observation obs;
  obs.geometry = kGeometry;
  obs.free_space = orfield::plan::leftTurnFreeSpace(kGeometry);
  obs.route_window.points = {{0.0, 0.0}, {8.0, 0.0}, {12.0, 4.0}, {12.0, 14.0}};
  for (const bool modular : {false, true}) {
    for (const double yaw : {0.0, M_PI}) {
      AuthorsRrtParams params =
          modular ? orfield::plan::authorsModularParams() : AuthorsRrtParams{};
      params.iterations = 1000000;
      PlanRequest request;
      request.field = &field;
      request.observation = &obs;
      request.start.yaw = yaw;
      request.time_budget_ms = 1e-3;
      PlanResult result;
      orfield::core::Status status;
      const double ms = orfield::pipeline::budgetMs(
          [&] { status = orfield::plan::planAuthorsRrt(request, params, &result); });
      ASSERT_TRUE(status.isOk());
      EXPECT_LT(ms, 50.0);
      EXPECT_LT(result.debug.iterations, 100);
      ASSERT_FALSE(result.path.empty())
          << "modular " << modular << " yaw " << yaw << ": " << result.debug.note;
      EXPECT_EQ(result.path.points.front(), Eigen::Vector2d::Zero());
    }
  }
}

TEST(AuthorsRrt, RefusesBadInputWithAReason) {
  const OrField field = orfield::plan::straightCorridorField(kGeometry);
  PlanRequest request;
  request.field = &field;
  PlanResult result;
  AuthorsRrtParams params;
  params.iterations = -1;
  auto st = orfield::plan::planAuthorsRrt(request, params, &result);
  EXPECT_NE(st.message().find("iterations"), std::string::npos) << st.message();
  st = orfield::plan::planAuthorsRrt(request, orfield::plan::authorsModularParams(), &result);
  EXPECT_NE(st.message().find("route window"), std::string::npos) << st.message();
  EXPECT_EQ(result.debug.status, PlanStatus::kInvalidInput);
  request.field = nullptr;
  st = orfield::plan::planAuthorsRrt(request, AuthorsRrtParams{}, &result);
  EXPECT_FALSE(st.isOk()) << "the field planner needs a field";
  EXPECT_FALSE(orfield::plan::parseAuthorsSampler("mersenne").hasValue());
}

}  // namespace
