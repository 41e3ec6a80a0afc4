// The planning circle: a thin ring of cells at the radius, about 5.66 r cells.
#include <gtest/gtest.h>

#include <cstdlib>
#include <set>

#include "orfield/plan/planning_circle.hpp"

namespace {

TEST(PlanningCircle, HasAbout700CellsAt20MetresOn16CentimetreCells) {
  const auto g = orfield::core::GridGeometry::centred(0.16, 400, 400);
  const auto ring = orfield::plan::planningCircleCells(g, {0.0, 0.0}, 20.0);
  EXPECT_NEAR(static_cast<double>(ring.size()), 5.66 * 125, 20.0);
  std::set<std::pair<int, int>> unique;
  for (const auto& c : ring) {
    unique.insert({c.row, c.col});
    const double d = g.centreOf(c).norm();
    EXPECT_NEAR(d, 20.0, 0.16 * 0.75);
  }
  EXPECT_EQ(unique.size(), ring.size());
  // 8-connected: consecutive cells touch.
  for (std::size_t i = 1; i < ring.size(); ++i) {
    EXPECT_LE(std::abs(ring[i].row - ring[i - 1].row), 1);
    EXPECT_LE(std::abs(ring[i].col - ring[i - 1].col), 1);
  }
}

TEST(PlanningCircle, StartsStraightAheadAndDropsCellsOutsideTheGrid) {
  const auto g = orfield::core::GridGeometry::centred(1.0, 10, 10);
  const auto full = orfield::plan::planningCircleCells(g, {0.0, 0.0}, 3.0);
  ASSERT_FALSE(full.empty());
  EXPECT_GT(g.centreOf(full.front()).x(), 2.0);
  const auto clipped = orfield::plan::planningCircleCells(g, {0.0, 0.0}, 7.0);
  EXPECT_LT(clipped.size(), 5.66 * 7);
  EXPECT_TRUE(orfield::plan::planningCircleCells(g, {0.0, 0.0}, 0.0).empty());
}

}  // namespace
