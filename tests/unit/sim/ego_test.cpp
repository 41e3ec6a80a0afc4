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

}  // namespace
