// LiDAR simulator: HDL-64E ring layout and point count on a street, labels and intensity range,
// ground under the sensor at the mount height, Livox pattern not repeating.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "orfield/sim/ego.hpp"
#include "orfield/sim/lidar.hpp"

namespace {

using namespace orfield::sim;

const Town& testTown() {
  static const Town town = [] {
    TownParams p;
    p.size_m = 200;
    p.block_m = 60;
    return buildTown(p, 21).value();
  }();
  return town;
}

TEST(Lidar, Hdl64eHas64ElevationsFromPlus2ToMinus24) {
  const auto e = hdl64eElevationsDeg();
  ASSERT_EQ(e.size(), 64u);
  EXPECT_NEAR(e.front(), 2.0, 1e-9);
  EXPECT_NEAR(e.back(), -24.33, 1e-9);
  for (std::size_t i = 1; i < e.size(); ++i) EXPECT_LT(e[i], e[i - 1]);
}

TEST(Lidar, ScanOnAStreetHasKittiLikeCountLabelsAndGroundAtMountHeight) {
  const Town& town = testTown();
  auto route = planEgoRoute(town, EgoParams{}, 1);
  ASSERT_TRUE(route) << route.status().message();
  LidarParams lp;
  auto sim = LidarSimulator::create(town, lp);
  ASSERT_TRUE(sim) << sim.status().message();
  const auto pose = sensorPose(town, route->poses[20], lp.mount_height_m);
  const auto cloud = (*sim)->scan(pose, 20);
  EXPECT_GT(cloud.size(), 60000u);
  EXPECT_LT(cloud.size(), 134000u);
  ASSERT_EQ(cloud.labels.size(), cloud.size());
  std::set<std::uint16_t> labels(cloud.labels.begin(), cloud.labels.end());
  EXPECT_TRUE(labels.count(label::kRoad));
  EXPECT_TRUE(labels.count(label::kBuilding));
  // Road points within 6 m lie 1.73 m below the sensor (gentle slope, no curb on the road).
  int near_road = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const auto& p = cloud.points[i];
    EXPECT_GE(p.intensity, 0.f);
    EXPECT_LE(p.intensity, 1.f);
    if (cloud.labels[i] == label::kRoad && std::hypot(p.x, p.y) < 6.0) {
      EXPECT_NEAR(p.z, -1.73, 0.12);
      ++near_road;
    }
  }
  EXPECT_GT(near_road, 500);
}

TEST(Lidar, LivoxPatternDoesNotRepeatAndStaysInItsFieldOfView) {
  LidarParams lp;
  lp.model = "livox_mid360";
  auto sim = LidarSimulator::create(testTown(), lp);
  ASSERT_TRUE(sim) << sim.status().message();
  const auto a = (*sim)->rayDirections(0), b = (*sim)->rayDirections(1);
  ASSERT_EQ(a.size(), 20000u);
  for (const auto& d : a) {
    const double el = std::asin(d.z()) * 180.0 / M_PI;
    EXPECT_GE(el, -7.0 - 1e-3);
    EXPECT_LE(el, 52.0 + 1e-3);
  }
  EXPECT_GT((a[0] - b[0]).norm(), 1e-3);
  EXPECT_GT((a[1000] - b[1000]).norm(), 1e-3);
}

TEST(Lidar, RejectsAnUnknownModel) {
  LidarParams lp;
  lp.model = "hdl32";
  auto sim = LidarSimulator::create(testTown(), lp);
  ASSERT_FALSE(sim);
  EXPECT_NE(sim.status().message().find("lidar.model = 'hdl32'"), std::string::npos);
}

}  // namespace
