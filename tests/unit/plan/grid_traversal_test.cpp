// Exact grid traversal: every cell a segment crosses, edge-connected, nothing else.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <utility>
#include <vector>

#include "orfield/plan/grid_traversal.hpp"

namespace {

using orfield::core::CellIndex;
using orfield::plan::traverseCellCoords;

std::vector<CellIndex> cellsOf(Eigen::Vector2d a, Eigen::Vector2d b) {
  std::vector<CellIndex> cells;
  traverseCellCoords(a, b, [&](CellIndex c) {
    cells.push_back(c);
    return true;
  });
  return cells;
}

// Brute force: cells whose square the segment really passes through (dense sampling).
std::set<std::pair<int, int>> sampledCells(Eigen::Vector2d a, Eigen::Vector2d b) {
  std::set<std::pair<int, int>> s;
  const int n = 200000;
  for (int i = 0; i <= n; ++i) {
    const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(i) / n);
    s.insert({static_cast<int>(std::floor(p.x())), static_cast<int>(std::floor(p.y()))});
  }
  return s;
}

TEST(GridTraversal, AHorizontalSegmentVisitsEachColumnOnce) {
  const auto cells = cellsOf({2.5, 0.5}, {2.5, 4.5});
  ASSERT_EQ(cells.size(), 5u);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(cells[i], (CellIndex{2, i}));
}

TEST(GridTraversal, ASegmentInsideOneCellVisitsThatCell) {
  const auto cells = cellsOf({3.2, 7.1}, {3.8, 7.9});
  ASSERT_EQ(cells.size(), 1u);
  EXPECT_EQ(cells[0], (CellIndex{3, 7}));
}

TEST(GridTraversal, ObliqueSegmentsVisitExactlyTheCellsTheyCross) {
  const std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> cases = {
      {{0.3, 0.2}, {7.9, 3.4}},
      {{10.7, 2.1}, {1.2, 9.6}},
      {{4.5, 4.5}, {-3.2, 1.7}},
      {{0.1, 9.9}, {9.9, 0.13}},
      {{5.25, 5.5}, {5.75, -6.3}}};
  for (const auto& [a, b] : cases) {
    const auto cells = cellsOf(a, b);
    std::set<std::pair<int, int>> visited;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      visited.insert({cells[i].row, cells[i].col});
      if (i > 0) {
        EXPECT_EQ(
            std::abs(cells[i].row - cells[i - 1].row) + std::abs(cells[i].col - cells[i - 1].col),
            1)
            << "consecutive cells must share an edge";
      }
    }
    EXPECT_EQ(visited.size(), cells.size()) << "no cell twice";
    EXPECT_EQ(visited, sampledCells(a, b));
  }
}

TEST(GridTraversal, StopsWhenTheVisitorSaysSo) {
  int seen = 0;
  const int n = traverseCellCoords({0.5, 0.5}, {0.5, 10.5}, [&](CellIndex) { return ++seen < 3; });
  EXPECT_EQ(n, 3);
  EXPECT_EQ(seen, 3);
}

TEST(GridTraversal, MetricSegmentsFollowTheGridConvention) {
  // Straight ahead from the ego of a centred 10 x 10 grid: rows decrease, the column stays.
  const auto g = orfield::core::GridGeometry::centred(1.0, 10, 10);
  std::vector<CellIndex> cells;
  orfield::plan::traverseCells(g, {0.5, 0.5}, {3.5, 0.5}, [&](CellIndex c) {
    cells.push_back(c);
    return true;
  });
  ASSERT_EQ(cells.size(), 4u);
  EXPECT_EQ(cells.front(), g.cellOf({0.5, 0.5}));
  EXPECT_EQ(cells.back(), g.cellOf({3.5, 0.5}));
  EXPECT_EQ(cells.back().row, cells.front().row - 3);
}

}  // namespace
