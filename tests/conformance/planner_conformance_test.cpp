// Planner-specific conformance battery, run against every planner plugin the build produces:
// straight corridor -> straight path, left turn at a junction -> left turn, reported energy =
// energy re-integrated along the returned path, same seed -> same path, budget respected, and
// empty / NaN / all-zero fields give a Status (or a documented fallback), never a crash.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "conformance_util.hpp"
#include "orfield/observe/curve.hpp"
#include "orfield/observe/initial_field.hpp"
#include "orfield/pipeline/tools/plugin_check.hpp"
#include "orfield/plan/field_energy.hpp"
#include "orfield/plan/synthetic_fields.hpp"

namespace orfield::conformance {
namespace {

// Planners that by design follow neither the field nor the route (documented in their README).
const std::set<std::string> kIgnoresFieldAndRoute = {"template"};
// Learned planners whose turn is measured, not held to the outgoing road: the end-to-end baseline
// turns left at the synthetic junction but ends 5.4 m wide of the outgoing road (its README, and
// the paper's finding that En. is imprecise at turns). Only the turn's direction is checked.
const std::set<std::string> kTurnDirectionOnly = {"end_to_end"};

bool isPlanner(const std::string& type) {
  auto found = host().find(type);
  return found && found.value()->kind == plugin::PluginKind::kPlanner;
}

// A configured planner; wrappers with a required `base` get field_bezier as their base.
std::shared_ptr<plugin::Planner> makePlanner(const std::string& type) {
  plugin::PluginContext ctx = defaultContext(type);
  if (hasRequiredParams(type)) {
    const auto* spec = info(type).schema->find("base");
    if (spec == nullptr) return nullptr;
    ctx.params["base"] = "field_bezier";
    ctx.planner = [](const std::string& id) -> core::Expected<std::shared_ptr<plugin::Planner>> {
      auto p = host().createPlanner(id, defaultContext(id));
      if (!p) return p.status();
      return p.value();
    };
  }
  auto planner = host().createPlanner(type, ctx);
  EXPECT_TRUE(planner.hasValue()) << type << ": " << planner.status().toString();
  return planner ? planner.value() : nullptr;
}

struct Scene {
  core::GridGeometry geometry = core::GridGeometry::centred(0.16, 400, 400);
  core::OrField field;
  core::Observation obs;
};

Scene straightScene() {
  Scene s;
  s.field = plan::straightCorridorField(s.geometry);
  s.obs = straightRoadObservation();
  return s;
}

// The BEV of a free space as a scan shows it: ground on the free cells, a facade (high, dense)
// within 1 m of them, nothing observed farther away.
core::Grid<std::array<float, 3>> bevOf(const core::Grid<std::uint8_t>& free) {
  const core::GridGeometry& g = free.geometry();
  core::Grid<std::array<float, 3>> bev(g, {0.f, 0.f, 0.f});
  const int reach = static_cast<int>(std::ceil(1.0 / g.resolution_m));
  for (int r = 0; r < g.rows; ++r) {
    for (int c = 0; c < g.cols; ++c) {
      if (free.at(r, c)) {
        bev.at(r, c) = {0.25f, 0.42f, 0.5f};
        continue;
      }
      for (int dr = -reach; dr <= reach && bev.at(r, c)[1] == 0.f; dr += reach) {
        for (int dc = -reach; dc <= reach; dc += reach) {
          if (free.contains({r + dr, c + dc}) && free.at(r + dr, c + dc)) {
            bev.at(r, c) = {0.2f, 1.0f, 0.9f};
            break;
          }
        }
      }
    }
  }
  return bev;
}

Scene leftTurnScene() {
  Scene s;  // junction 8 m ahead, 4 m turn radius: the outgoing road runs along x = 12 m
  s.field = plan::leftTurnField(s.geometry);
  s.obs.geometry = s.geometry;
  s.obs.free_space = plan::leftTurnFreeSpace(s.geometry);
  s.obs.route_window.points = {{-10.0, 0.0}, {0.0, 0.0}, {8.0, 0.0}, {12.0, 4.0}, {12.0, 16.0}};
  // What a learned planner reads: the BEV, and the initial field and distance map of the route.
  s.obs.bev = bevOf(*s.obs.free_space);
  auto curve = observe::fitCurve(s.obs.route_window, {});
  EXPECT_TRUE(curve) << curve.status().toString();
  if (!curve) return s;
  s.obs.curve = curve->path();
  s.obs.initial_field = core::OrField(s.geometry);
  s.obs.distance_map = core::Grid<float>(s.geometry, 0.f);
  observe::initialFieldFromCurve(*curve, s.geometry, {}, &*s.obs.initial_field,
                                 &*s.obs.distance_map);
  return s;
}

plugin::PlanRequest requestFor(const Scene& s, double budget_ms = 2000.0) {
  plugin::PlanRequest r;
  r.field = &s.field;
  r.observation = &s.obs;
  r.time_budget_ms = budget_ms;
  r.seed = 42;
  return r;
}

// Runs over every built type (the list needs no plugin loading at start-up); non-planners skip.
class PlannerConformance : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    if (!isPlanner(GetParam())) GTEST_SKIP() << GetParam() << " is not a planner";
  }
};
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(PlannerConformance);

TEST_P(PlannerConformance, AStraightCorridorGivesAStraightPath) {
  if (kIgnoresFieldAndRoute.count(GetParam())) GTEST_SKIP() << "drives straight by design";
  auto planner = makePlanner(GetParam());
  ASSERT_TRUE(planner);
  const Scene s = straightScene();
  plugin::PlanResult result;
  ASSERT_TRUE(planner->plan(requestFor(s), &result).isOk()) << result.debug.note;
  ASSERT_GE(result.path.size(), 2u);
  EXPECT_NEAR((result.path.points.front() - Eigen::Vector2d::Zero()).norm(), 0.0, 1e-9)
      << "starts at the exact start pose";
  EXPECT_GT(result.path.points.back().x(), 15.0);
  // Road half width 3.5 m + 1 m: sampling planners (Field-RRT* at the paper's 1 m step) wander.
  for (const auto& p : result.path.points) EXPECT_LT(std::abs(p.y()), 4.5) << "stays near the road";
  EXPECT_LT(std::abs(result.path.points.back().y()), 2.5) << "ends near the centre line";
}

TEST_P(PlannerConformance, ALeftTurnAtAJunctionGivesALeftTurn) {
  if (kIgnoresFieldAndRoute.count(GetParam())) GTEST_SKIP() << "drives straight by design";
  auto planner = makePlanner(GetParam());
  ASSERT_TRUE(planner);
  const Scene s = leftTurnScene();
  plugin::PlanResult result;
  ASSERT_TRUE(planner->plan(requestFor(s), &result).isOk()) << result.debug.note;
  ASSERT_GE(result.path.size(), 2u);
  const Eigen::Vector2d end = result.path.points.back();
  EXPECT_GT(end.y(), 8.0) << "turned left";
  if (kTurnDirectionOnly.count(GetParam())) {
    RecordProperty("end_x_m", std::to_string(end.x()));
    return;
  }
  EXPECT_NEAR(end.x(), 12.0, 4.5) << "on the outgoing road (x = 12 m, half width 3.5 m + 1 m)";
}

TEST_P(PlannerConformance, ReportedEnergyEqualsTheEnergyAlongThePath) {
  auto planner = makePlanner(GetParam());
  ASSERT_TRUE(planner);
  const Scene s = leftTurnScene();
  plugin::PlanResult result;
  ASSERT_TRUE(planner->plan(requestFor(s), &result).isOk());
  if (std::isnan(result.debug.energy)) GTEST_SKIP() << "planner reports no energy";
  EXPECT_NEAR(result.debug.energy, plan::FieldEnergy(s.field).path(result.path), 1e-6);
}

TEST_P(PlannerConformance, TheSameSeedGivesTheSamePath) {
  auto planner = makePlanner(GetParam());
  ASSERT_TRUE(planner);
  const Scene s = leftTurnScene();
  plugin::PlanResult a, b;
  ASSERT_TRUE(planner->plan(requestFor(s), &a).isOk());
  ASSERT_TRUE(planner->plan(requestFor(s), &b).isOk());
  ASSERT_EQ(a.path.size(), b.path.size());
  for (std::size_t i = 0; i < a.path.size(); ++i) EXPECT_EQ(a.path.points[i], b.path.points[i]);
}

TEST_P(PlannerConformance, TheTimeBudgetIsRespected) {
  auto planner = makePlanner(GetParam());
  ASSERT_TRUE(planner);
  const Scene s = leftTurnScene();
  plugin::PlanResult result;
  core::Status status;
  // Timed as `orfield plugins check` times it (the smaller of wall and process CPU time).
  const double ms = pipeline::budgetMs(
      [&] { status = planner->plan(requestFor(s, pipeline::kPlannerBudgetMs), &result); });
  ASSERT_TRUE(status.isOk()) << status.toString();
  // The slack of `orfield plugins check` (pipeline/tools/plugin_check.hpp): budgets are checked
  // between candidates / iterations, not inside them.
  EXPECT_LT(ms, pipeline::kPlannerBudgetMs + pipeline::kPlannerBudgetSlackMs);
  EXPECT_FALSE(result.path.empty()) << "anytime: a best-effort path when time runs out";
}

TEST_P(PlannerConformance, EmptyNanAndZeroFieldsGiveAStatusNeverACrash) {
  auto planner = makePlanner(GetParam());
  ASSERT_TRUE(planner);
  Scene s = leftTurnScene();
  core::OrField nan_field = s.field;
  nan_field.at({120, 200}) = {std::nanf(""), 0.f};
  const std::vector<core::OrField> bad = {core::OrField(), nan_field, core::OrField(s.geometry)};
  for (const core::OrField& f : bad) {
    plugin::PlanRequest request = requestFor(s);
    request.field = &f;
    plugin::PlanResult result;
    core::Status st;
    EXPECT_NO_THROW(st = planner->plan(request, &result));
    if (st.isOk()) {
      // Documented fallback: a path that does not depend on the field, and no energy claimed
      // from a broken field.
      EXPECT_FALSE(result.path.empty());
    } else {
      EXPECT_NE(st.code(), core::StatusCode::kInternal) << st.toString();
      EXPECT_FALSE(st.message().empty());
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllPlanners, PlannerConformance,
                         ::testing::ValuesIn(builtPluginTypes(plugin::PluginKind::kPlanner)),
                         testName);

}  // namespace
}  // namespace orfield::conformance
