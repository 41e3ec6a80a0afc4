// EDT and nearest-seed transforms against brute force; grid Dijkstra costs.
#include <gtest/gtest.h>

#include <random>

#include "orfield/observe/distance_transform.hpp"
#include "orfield/observe/grid_dijkstra.hpp"

namespace {

using namespace orfield::observe;
using orfield::core::CellIndex;
using orfield::core::GridGeometry;

TEST(DistanceTransform, NearestSeedMatchesBruteForceWithSeedsOutsideTheGrid) {
  const GridGeometry g = GridGeometry::centred(0.16, 37, 53);
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> r(-20, 56), c(-30, 80);
  std::vector<CellIndex> seeds;
  for (int i = 0; i < 25; ++i) seeds.push_back({r(rng), c(rng)});
  const NearestSeed ns = nearestSeedTransform(g, seeds);
  for (int row = 0; row < g.rows; ++row) {
    for (int col = 0; col < g.cols; ++col) {
      double best = 1e18;
      for (const auto& s : seeds) best = std::min(best, std::hypot(s.row - row, s.col - col));
      ASSERT_NEAR(ns.distance.at(row, col), best, 1e-3) << row << " " << col;
      const auto& s = seeds[ns.nearest.at(row, col)];
      ASSERT_NEAR(std::hypot(s.row - row, s.col - col), best, 1e-3);
    }
  }
}

TEST(DistanceTransform, MaskDistanceMatchesBruteForce) {
  const GridGeometry g = GridGeometry::centred(0.16, 41, 29);
  orfield::core::Grid<std::uint8_t> mask(g, 1);
  std::mt19937 rng(5);
  std::bernoulli_distribution zero(0.03);
  for (auto& v : mask.values()) v = zero(rng) ? 0 : 1;
  orfield::core::Grid<std::int32_t> nearest;
  const auto d = maskDistance(mask, &nearest);
  for (int row = 0; row < g.rows; ++row) {
    for (int col = 0; col < g.cols; ++col) {
      double best = 1e18;
      for (int r = 0; r < g.rows; ++r) {
        for (int c = 0; c < g.cols; ++c) {
          if (!mask.at(r, c)) best = std::min(best, std::hypot(r - row, c - col));
        }
      }
      ASSERT_NEAR(d.at(row, col), best, 1e-3);
      const int n = nearest.at(row, col);
      ASSERT_EQ(mask.data()[n], 0);
    }
  }
}

TEST(GridDijkstra, CostsAreEightConnectedAndWallsAreRespected) {
  const GridGeometry g = GridGeometry::centred(1.0, 10, 10);
  orfield::core::Grid<std::uint8_t> free(g, 1);
  const auto open = gridDijkstra(free, {{0, 0}});
  EXPECT_NEAR(open.cost.at(3, 5), 3 * std::sqrt(2.0) + 2, 1e-4);
  for (int r = 0; r < 9; ++r) free.at(r, 5) = 0;  // a wall with a gap at the bottom row
  const auto walled = gridDijkstra(free, {{0, 0}});
  EXPECT_GT(walled.cost.at(0, 9), 9.0 + 8.0);
  const auto path = traceToSource(walled, {0, 9});
  ASSERT_FALSE(path.empty());
  EXPECT_EQ(path.back(), (CellIndex{0, 0}));
  for (const auto& c : path) EXPECT_TRUE(free.at(c));
}

}  // namespace
