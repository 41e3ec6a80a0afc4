// Ego route: driven in drivable space, 10 Hz, speed and lateral acceleration limits, the U-turn,
// and OSM noise within its configured bounds.
#include <gtest/gtest.h>

#include <cmath>

#include "orfield/sim/ego.hpp"
#include "orfield/sim/osm_noise.hpp"

namespace {

using namespace orfield::sim;

const Town& testTown() {
  static const Town town = [] {
    TownParams p;
    p.size_m = 200;
    p.block_m = 60;
    return buildTown(p, 4).value();
  }();
  return town;
}

TEST(EgoRoute, StaysOnTheRoadAt10HzWithinTheSpeedLimit) {
  EgoParams ep;
  auto r = planEgoRoute(testTown(), ep, 2);
  ASSERT_TRUE(r) << r.status().message();
  ASSERT_GT(r->poses.size(), 100u);
  int off_road = 0;
  for (std::size_t i = 0; i < r->poses.size(); ++i) {
    if (!testTown().drivable(r->poses[i].x, r->poses[i].y)) ++off_road;
    EXPECT_LE(r->speeds_mps[i], ep.speed_max_mps + 1e-9);
    if (i > 0) {
      EXPECT_NEAR(r->stamps_s[i] - r->stamps_s[i - 1], 0.1, 1e-9);
    }
  }
  EXPECT_LT(off_road, static_cast<int>(r->poses.size() / 50)) << off_road << " poses off the road";
  EXPECT_TRUE(r->has_u_turn);
  // Somewhere the heading reverses (the U-turn).
  double max_turn = 0;
  for (std::size_t i = 0; i + 60 < r->poses.size(); ++i) {
    max_turn = std::max(max_turn,
                        std::abs(orfield::core::wrapAngle(r->poses[i + 60].yaw - r->poses[i].yaw)));
  }
  EXPECT_GT(max_turn, 2.8);
}

TEST(EgoRoute, RightHandLaneIsRightOfTheCentreline) {
  auto r = planEgoRoute(testTown(), EgoParams{}, 9);
  ASSERT_TRUE(r);
  // Mid-route pose: the nearest centreline point lies to its left.
  int left = 0, total = 0;
  for (std::size_t i = 50; i < r->poses.size(); i += 37) {
    const auto& p = r->poses[i];
    double best = 1e9;
    Eigen::Vector2d q;
    for (const auto& c : r->centreline.points) {
      if ((c - p.translation()).norm() < best) best = (c - p.translation()).norm(), q = c;
    }
    const Eigen::Vector2d rel = p.inverse().transform(q);
    if (best > 0.5 && best < 8.0) {
      ++total;
      if (rel.y() > 0) ++left;
    }
  }
  ASSERT_GT(total, 5);
  EXPECT_GT(left, total * 8 / 10);
}

TEST(OsmNoise, OffsetAndRotationWithinBoundsAndRouteFollowsTheNoisyWays) {
  auto r = planEgoRoute(testTown(), EgoParams{}, 2);
  ASSERT_TRUE(r);
  const auto truth = testTown().toRoadGraph(48.98, 8.39);
  OsmNoiseParams np;
  auto noisy = applyOsmNoise(truth, r->legs, np, 5);
  ASSERT_TRUE(noisy) << noisy.status().message();
  EXPECT_GE(noisy->offset_m, 1.0);
  EXPECT_LE(noisy->offset_m, 6.0);
  EXPECT_LE(std::abs(noisy->rotation_deg), 3.0);
  const auto clean = routeAlongWays(truth, r->legs);
  EXPECT_NEAR(noisy->route.lengthM(), clean.lengthM(), 0.1 * clean.lengthM());
  // Noise moves the route: the start point is displaced by roughly the offset.
  const double d0 = (noisy->route.points.front() - clean.points.front()).norm();
  EXPECT_GT(d0, 0.2);
  EXPECT_LT(d0, 6.0 + 3.0 + 4 * np.jitter_m + 0.06 * clean.lengthM());
  auto bad = osmNoiseParamsFromYaml(YAML::Load("{offset_min_m: 7, offset_max_m: 6}"), "n.yaml");
  EXPECT_FALSE(bad);
}

TEST(OsmNoise, WarpOffLeavesEveryOtherDrawUnchanged) {
  auto r = planEgoRoute(testTown(), EgoParams{}, 2);
  ASSERT_TRUE(r);
  const auto truth = testTown().toRoadGraph(48.98, 8.39);
  auto p = osmNoiseParamsFromYaml(YAML::Load("{warp_m: 0, warp_wavelength_m: 250}"), "n.yaml");
  ASSERT_TRUE(p) << p.status().message();
  auto a = applyOsmNoise(truth, r->legs, OsmNoiseParams{}, 5);
  auto b = applyOsmNoise(truth, r->legs, *p, 5);
  ASSERT_TRUE(a && b);
  ASSERT_EQ(a->route.size(), b->route.size());
  for (std::size_t i = 0; i < a->route.size(); ++i) {
    EXPECT_EQ(a->route.points[i], b->route.points[i]) << i;
  }
}

TEST(OsmNoise, WarpIsSmoothWithTheConfiguredRms) {
  auto r = planEgoRoute(testTown(), EgoParams{}, 2);
  ASSERT_TRUE(r);
  const auto truth = testTown().toRoadGraph(48.98, 8.39);
  OsmNoiseParams off;  // everything else off: the route moves by the warp alone
  off.offset_min_m = off.offset_max_m = 0;
  off.rotation_max_deg = off.jitter_m = off.decimation_m = off.centreline_shift_m = 0;
  off.spurious_ways = 0;
  OsmNoiseParams on = off;
  on.warp_m = 4.0;
  on.warp_wavelength_m = 400.0;
  double ms = 0.0, max_step_change = 0.0;
  std::size_t n = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    auto a = applyOsmNoise(truth, r->legs, off, seed);
    auto b = applyOsmNoise(truth, r->legs, on, seed);
    ASSERT_TRUE(a && b);
    ASSERT_EQ(a->route.size(), b->route.size());
    for (std::size_t i = 0; i < a->route.size(); ++i) {
      const Eigen::Vector2d d = b->route.points[i] - a->route.points[i];
      ms += d.squaredNorm();
      ++n;
      if (i == 0) continue;
      const double step = (a->route.points[i] - a->route.points[i - 1]).norm();
      const Eigen::Vector2d dp = b->route.points[i - 1] - a->route.points[i - 1];
      // The displacement changes by at most |grad| x step; 4 waves of amplitude 4 m and
      // wavelength >= 200 m have |grad| <= 4 x 4 x 2 pi / 200 = 0.50.
      if (step > 0) max_step_change = std::max(max_step_change, (d - dp).norm() / step);
    }
  }
  const double rms_per_axis = std::sqrt(ms / static_cast<double>(n) / 2.0);
  EXPECT_GT(rms_per_axis, 2.0);
  EXPECT_LT(rms_per_axis, 7.0);
  EXPECT_LT(max_step_change, 0.51);
  EXPECT_FALSE(osmNoiseParamsFromYaml(YAML::Load("{warp_m: -1}"), "n.yaml"));
  EXPECT_FALSE(osmNoiseParamsFromYaml(YAML::Load("{warp_wavelength_m: 1}"), "n.yaml"));
}

}  // namespace
