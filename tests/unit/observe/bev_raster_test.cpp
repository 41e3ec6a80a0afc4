// BEV rasterisation: cell placement follows core/grid.hpp and the features follow the paper.
#include <gtest/gtest.h>

#include <cmath>

#include "orfield/observe/bev_raster.hpp"

namespace {

using orfield::observe::BevParams;
using orfield::observe::rasterizeBev;

TEST(BevRaster, PlacesPointsByTheGridConventionWithPaperFeatures) {
  BevParams p;  // 400 x 400 at 0.16 m, sensor 1.73 m
  orfield::core::PointCloud cloud;
  // Three points in one cell 10 m ahead, 2 m left, ground level and 1 m up.
  cloud.points = {
      {10.05f, 2.05f, -1.73f, 0.2f}, {10.05f, 2.05f, -0.73f, 0.4f}, {10.05f, 2.05f, -1.73f, 0.6f}};
  const auto bev = rasterizeBev(cloud, p);
  const auto cell = p.geometry.cellOf({10.05, 2.05});
  EXPECT_EQ(cell.row, 137);  // (32 - 10.05) / 0.16 = 137.2
  EXPECT_EQ(cell.col, 187);  // (32 - 2.05) / 0.16 = 187.2
  const auto& f = bev.at(cell);
  EXPECT_NEAR(f[0], 0.4f, 1e-6f);                            // mean intensity
  EXPECT_NEAR(f[1], (1.0f + 2.5f) / 6.0f, 1e-5f);            // max height over [-2.5, 3.5]
  EXPECT_NEAR(f[2], std::log(4.f) / std::log(64.f), 1e-6f);  // density
  // Everything else empty.
  double total = 0;
  for (const auto& v : bev.values()) total += v[0] + v[1] + v[2];
  EXPECT_NEAR(total, f[0] + f[1] + f[2], 1e-4);
}

TEST(BevRaster, DropsPointsOutsideTheGridAndTheHeightWindowAndSaturatesDensity) {
  BevParams p;
  orfield::core::PointCloud cloud;
  cloud.points.push_back({40.f, 0.f, 0.f, 1.f});  // beyond the front edge
  cloud.points.push_back({0.f, 0.f, 3.0f, 1.f});  // 4.73 m above the ground
  cloud.points.push_back({NAN, 0.f, 0.f, 1.f});   // not finite
  for (int i = 0; i < 100; ++i) cloud.points.push_back({-5.f, -5.f, -1.73f, 1.f});
  const auto bev = rasterizeBev(cloud, p);
  EXPECT_FLOAT_EQ(bev.at(p.geometry.cellOf({-5.0, -5.0}))[2], 1.0f);
  EXPECT_FLOAT_EQ(bev.at(p.geometry.egoCell())[2], 0.0f);
}

// Far-off and non-finite points are dropped and counted; before, x = -1e30 went through an
// out-of-range float-to-int cast and landed in the grid (issue 16 item 9).
TEST(BevRaster, FarAndNonFinitePointsAreDroppedAndCounted) {
  BevParams p;
  orfield::core::PointCloud cloud;
  cloud.points = {{-1e30f, 0.f, -1.73f, 1.f},    {1e30f, 0.f, -1.73f, 1.f},
                  {0.f, -1e30f, -1.73f, 1.f},    {0.f, 1e30f, -1.73f, 1.f},
                  {-INFINITY, 0.f, -1.73f, 1.f}, {0.f, INFINITY, -1.73f, 1.f},
                  {0.f, 0.f, NAN, 1.f},          {0.f, 0.f, -1.73f, NAN},
                  {-31.99f, 31.99f, -1.73f, 1.f}};  // the last row, first col: kept
  orfield::observe::BevDrops drops;
  const auto bev = rasterizeBev(cloud, p, &drops);
  EXPECT_EQ(drops.non_finite, 4u);
  EXPECT_EQ(drops.outside, 4u);
  int occupied = 0;
  for (const auto& v : bev.values()) occupied += v[2] > 0.f;
  EXPECT_EQ(occupied, 1);
  EXPECT_GT(bev.at({399, 0})[2], 0.f);
}

TEST(BevRaster, HonoursAnotherGeometry) {
  BevParams p;
  p.geometry = orfield::core::GridGeometry::centred(0.16, 224, 224);  // the campus grid
  p.sensor_height_m = 0.7;
  orfield::core::PointCloud cloud;
  cloud.points.push_back({17.0f, -17.0f, -0.7f, 0.5f});
  const auto bev = rasterizeBev(cloud, p);
  EXPECT_EQ(bev.rows(), 224);
  EXPECT_NEAR(bev.at(p.geometry.cellOf({17.0, -17.0}))[1], 2.5f / 6.f, 1e-5f);
  BevParams bad;
  bad.z_min_m = 1.0;
  bad.z_max_m = 0.0;
  EXPECT_FALSE(bad.validate().isOk());
}

}  // namespace
