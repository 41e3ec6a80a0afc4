// The segmentation planner (Se.): its waypoint scoring against hand-computed terms, the change
// term's history (the previous choice, in the current ego frame, only within 2.1 s, gone after a
// reset), the plugin on a T junction (frontier waypoints, the one the route turns to, a path on
// the free space) and its Statuses on bad input.
#include <gtest/gtest.h>

#include <any>
#include <cmath>
#include <memory>

#include "orfield/core/frame.hpp"
#include "planner_test_util.hpp"
#include "segmentation_scoring.hpp"

namespace {

using orfield_segmentation::History;
using orfield_segmentation::scoreWaypoints;
using V = Eigen::Vector2d;

// --- the scoring alone -------------------------------------------------------------------------

TEST(SegmentationScoring, TJunctionTermsAndChoiceAsComputedByHand) {
  // Waypoints left, right and back of a T junction; the route turns left to g = (6, 12).
  const std::vector<V> w = {{6.0, 15.0}, {6.0, -15.0}, {-15.0, 0.0}};
  const V s(0.0, 0.0), g(6.0, 12.0);
  const auto scored = scoreWaypoints(w, s, g, {}, {});
  ASSERT_EQ(scored.size(), 3u);
  // Raw terms.
  EXPECT_NEAR(scored[0].raw.osm_m, 3.0, 1e-12);
  EXPECT_NEAR(scored[1].raw.osm_m, 27.0, 1e-12);
  EXPECT_NEAR(scored[2].raw.osm_m, std::sqrt(21.0 * 21.0 + 12.0 * 12.0), 1e-12);
  EXPECT_NEAR(scored[0].raw.distance_m, std::sqrt(261.0), 1e-12);
  EXPECT_NEAR(scored[2].raw.distance_m, 15.0, 1e-12);
  const double bearing_g = std::atan2(12.0, 6.0), bearing_l = std::atan2(15.0, 6.0);
  EXPECT_NEAR(scored[0].raw.angle_rad, bearing_l - bearing_g, 1e-12);
  EXPECT_NEAR(scored[1].raw.angle_rad, bearing_l + bearing_g, 1e-12);
  EXPECT_NEAR(scored[2].raw.angle_rad, M_PI - bearing_g, 1e-12);
  // Min-max goodness: osm and angle lower-better, distance higher-better, change absent.
  const double osm_b = (27.0 - std::sqrt(585.0)) / 24.0;
  const double angle_b = ((bearing_l + bearing_g) - (M_PI - bearing_g)) / (2.0 * bearing_g);
  EXPECT_NEAR(scored[0].goodness.osm_m, 1.0, 1e-12);
  EXPECT_NEAR(scored[1].goodness.osm_m, 0.0, 1e-12);
  EXPECT_NEAR(scored[2].goodness.osm_m, osm_b, 1e-12);
  EXPECT_NEAR(scored[0].goodness.distance_m, 1.0, 1e-12);
  EXPECT_NEAR(scored[1].goodness.distance_m, 1.0, 1e-12);
  EXPECT_NEAR(scored[2].goodness.distance_m, 0.0, 1e-12);
  EXPECT_NEAR(scored[2].goodness.angle_rad, angle_b, 1e-12);
  for (const auto& sw : scored) EXPECT_EQ(sw.goodness.change_m, 0.0);
  // Weighted sums 1.2 / 0.7 / 1.4 / 1.0.
  EXPECT_NEAR(scored[0].score, 1.2 + 0.7 + 1.4, 1e-12);
  EXPECT_NEAR(scored[1].score, 0.7, 1e-12);
  EXPECT_NEAR(scored[2].score, 1.2 * osm_b + 1.4 * angle_b, 1e-12);
  EXPECT_EQ(orfield_segmentation::bestWaypoint(scored), 0) << "the left branch";
}

TEST(SegmentationScoring, TheChangeTermBreaksATieTowardsThePreviousChoice) {
  // Two branches symmetric about the route: every term but change ties.
  const std::vector<V> w = {{15.0, 3.0}, {15.0, -3.0}};
  const V s(0.0, 0.0), g(20.0, 0.0);
  const auto none = scoreWaypoints(w, s, g, {}, {});
  EXPECT_NEAR(none[0].score, none[1].score, 1e-12);
  const auto after_right = scoreWaypoints(w, s, g, {{15.0, -3.5}}, {});
  EXPECT_NEAR(after_right[1].goodness.change_m, 1.0, 1e-12);
  EXPECT_NEAR(after_right[0].goodness.change_m, 0.0, 1e-12);
  EXPECT_EQ(orfield_segmentation::bestWaypoint(after_right), 1);
  const auto after_left = scoreWaypoints(w, s, g, {{15.0, 2.0}, {14.0, 3.0}}, {});
  // Mean distances: left (1 + 1) / 2 = 1, right (5 + sqrt(1 + 36)) / 2.
  EXPECT_NEAR(after_left[0].raw.change_m, 1.0, 1e-12);
  EXPECT_NEAR(after_left[1].raw.change_m, (5.0 + std::sqrt(37.0)) / 2.0, 1e-12);
  EXPECT_EQ(orfield_segmentation::bestWaypoint(after_left), 0);
}

TEST(SegmentationScoring, PastChoicesAreInTheCurrentEgoFrameAndOnlyWithinTheWindow) {
  History h;
  const orfield::core::Pose2 first{0.0, 0.0, 0.0};
  orfield_segmentation::rememberChoice(&h, first, 0.0, 2.1, V(10.0, 5.0));
  const orfield::core::Pose2 moved{2.0, 1.0, M_PI / 2};  // 2 m, 1 m on and turned left
  const auto at_1s = orfield_segmentation::recentChoicesInEgo(h, moved, 1.0, 2.1);
  ASSERT_EQ(at_1s.size(), 1u);
  EXPECT_NEAR(at_1s[0].x(), 4.0, 1e-12);  // map (8, 4) from the ego, turned by -90 deg
  EXPECT_NEAR(at_1s[0].y(), -8.0, 1e-12);
  EXPECT_EQ(orfield_segmentation::recentChoicesInEgo(h, moved, 2.1, 2.1).size(), 1u)
      << "21 frames at 10 Hz: 2.1 s still counts";
  EXPECT_TRUE(orfield_segmentation::recentChoicesInEgo(h, moved, 2.2, 2.1).empty());
  EXPECT_TRUE(orfield_segmentation::recentChoicesInEgo(h, moved, 0.0, 2.1).empty())
      << "the same frame is no history";
  orfield_segmentation::rememberChoice(&h, moved, 3.0, 2.1, V(1.0, 0.0));
  EXPECT_EQ(h.choices.size(), 1u) << "the expired choice is dropped";
}

// --- the plugin on a grid ---------------------------------------------------------------------

// A T junction on a 200 x 200 grid of 0.16 m (ego at the centre, +-16 m): the road from behind
// (|y| < 3.5 m, x < 9.5 m) meets a crossing road 2.5 m < x < 9.5 m that runs to both side edges.
// Frontier waypoints: left (6, 15.4), right (6, -15.4), back (-15.4, 0).
orfield::core::Observation tJunction(const V& osm_goal, double stamp_s = 0.0) {
  orfield::core::Observation obs;
  obs.geometry = orfield::core::GridGeometry::centred(0.16, 200, 200);
  orfield::core::Grid<std::uint8_t> free(obs.geometry, 0);
  for (int r = 0; r < obs.geometry.rows; ++r) {
    for (int c = 0; c < obs.geometry.cols; ++c) {
      const V p = obs.geometry.centreOf({r, c});
      free.at(r, c) = ((std::abs(p.y()) < 3.5 && p.x() < 9.5) || std::abs(p.x() - 6.0) < 3.5);
    }
  }
  obs.free_space = std::move(free);
  obs.route_window.points = {{-10.0, 0.0}, {0.0, 0.0}, {6.0, 0.0}, osm_goal};
  auto frame = std::make_shared<orfield::core::Frame>();
  frame->stamp_s = stamp_s;
  obs.frame = frame;
  return obs;
}

class SegmentationPlugin : public ::testing::Test {
 protected:
  void SetUp() override {
    planner_ = orfield_planner_test::loadPlanner(host_, PLANNER_PLUGIN_DIR, "segmentation");
    ASSERT_TRUE(planner_);
  }
  orfield::plugin::PlanResult plan(const orfield::core::Observation& obs, std::any* state,
                                   orfield::core::Status* status = nullptr) {
    orfield::plugin::PlanRequest request;
    request.observation = &obs;
    request.seed = 3;
    request.state = state;
    orfield::plugin::PlanResult result;
    const orfield::core::Status st = planner_->plan(request, &result);
    if (status)
      *status = st;
    else
      EXPECT_TRUE(st.isOk()) << st.toString();
    return result;
  }
  orfield::plugin::PluginHost host_{orfield::log::makeLogger("test", spdlog::level::warn)};
  std::shared_ptr<orfield::plugin::Planner> planner_;
};

double freeShare(const orfield::core::Path& path, const orfield::core::Grid<std::uint8_t>& free) {
  int on = 0;
  for (const V& p : path.points) {
    const auto c = free.geometry().cellOf(p);
    on += free.geometry().contains(c) && free.at(c);
  }
  return static_cast<double>(on) / static_cast<double>(path.size());
}

TEST_F(SegmentationPlugin, GoesToTheFrontierTheRouteTurnsTo) {
  for (const double side : {1.0, -1.0}) {
    const auto obs = tJunction({6.0, 12.0 * side});
    const auto result = plan(obs, nullptr);
    ASSERT_EQ(result.path.size(), 101u);
    EXPECT_EQ(result.path.points.front(), V::Zero()) << "starts at the exact start";
    EXPECT_NEAR(result.path.points.back().x(), 6.0, 0.2) << result.debug.note;
    EXPECT_NEAR(result.path.points.back().y(), 15.36 * side, 0.2) << result.debug.note;
    EXPECT_NE(result.debug.note.find("of 3 candidates (3 frontiers)"), std::string::npos)
        << result.debug.note;
    EXPECT_GE(freeShare(result.path, *obs.free_space), 0.9) << "the best curve keeps to the road";
    EXPECT_EQ(result.debug.candidates.size(), 100u);
    EXPECT_TRUE(std::isnan(result.debug.energy)) << "field-free";
  }
}

TEST_F(SegmentationPlugin, FallsBackToTheOsmGoalWhenNoWaypointIsNear) {
  const auto obs = tJunction({6.0, 120.0});  // 104 m beyond the left frontier
  const auto result = plan(obs, nullptr);
  EXPECT_EQ(result.path.points.back(), V(6.0, 120.0));
  EXPECT_EQ(result.debug.status, orfield::plugin::PlanStatus::kApproximateSolution);
  EXPECT_NE(result.debug.note.find("fell back to the OSM goal"), std::string::npos);
}

// Route goal straight ahead beyond the junction: left and right tie on every term but change.
TEST_F(SegmentationPlugin, ThePreviousChoiceDecidesATieOnlyWithinTheWindowAndUntilAReset) {
  const V ahead(12.0, 0.0);
  for (const double side : {1.0, -1.0}) {
    std::any state;
    plan(tJunction({6.0, 12.0 * side}, 0.0), &state);  // frame 0 turns to `side`
    ASSERT_TRUE(state.has_value()) << "the planner keeps its choice in the runner's slot";
    const auto next = plan(tJunction(ahead, 0.1), &state);
    EXPECT_NEAR(next.path.points.back().y(), 15.36 * side, 0.2) << next.debug.note;
    EXPECT_NE(next.debug.note.find("history 1"), std::string::npos) << next.debug.note;
  }
  std::any state;
  plan(tJunction({6.0, 12.0}, 0.0), &state);
  const auto late = plan(tJunction(ahead, 2.5), &state);  // beyond 2.1 s: no history
  EXPECT_NE(late.debug.note.find("history 0"), std::string::npos) << late.debug.note;
  plan(tJunction({6.0, 12.0}, 3.0), &state);
  state.reset();  // the runner's reset at a new sequence
  const auto fresh = plan(tJunction(ahead, 3.1), &state);
  EXPECT_NE(fresh.debug.note.find("history 0"), std::string::npos) << fresh.debug.note;
  const auto stateless = plan(tJunction(ahead, 3.2), nullptr);
  EXPECT_NE(stateless.debug.note.find("history 0"), std::string::npos) << stateless.debug.note;
}

TEST_F(SegmentationPlugin, BadInputGivesAStatus) {
  orfield::core::Status st;
  auto obs = tJunction({6.0, 12.0});
  obs.free_space.reset();
  auto r = plan(obs, nullptr, &st);
  EXPECT_EQ(st.code(), orfield::core::StatusCode::kInvalidArgument);
  EXPECT_NE(st.message().find("set observation.free_space"), std::string::npos) << st.message();
  EXPECT_EQ(r.debug.status, orfield::plugin::PlanStatus::kInvalidInput);

  obs = tJunction({6.0, 12.0});
  obs.route_window.points.clear();
  r = plan(obs, nullptr, &st);
  EXPECT_NE(st.message().find("route_window"), std::string::npos) << st.message();
  EXPECT_EQ(r.debug.status, orfield::plugin::PlanStatus::kInvalidInput);

  obs = tJunction({6.0, std::nan("")});
  r = plan(obs, nullptr, &st);
  EXPECT_NE(st.message().find("non-finite"), std::string::npos) << st.message();
  EXPECT_EQ(r.debug.status, orfield::plugin::PlanStatus::kInvalidInput);

  obs = tJunction({6.0, 12.0});
  orfield::plugin::PlanRequest request;
  request.observation = &obs;
  request.start.x = std::nan("");
  st = planner_->plan(request, &r);
  EXPECT_FALSE(st.isOk());
  EXPECT_EQ(r.debug.status, orfield::plugin::PlanStatus::kInvalidStart);
}

}  // namespace
