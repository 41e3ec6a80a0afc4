// The one grid convention: body frame x forward / y left, row 0 = front edge, col 0 = left edge.
#include "orfield/core/grid.hpp"

#include <gtest/gtest.h>

#include "orfield/core/typed_grid.hpp"

namespace orfield::core {
namespace {

TEST(GridGeometry, PaperDefaultPutsTheEgoAtTheCentre) {
  const GridGeometry g = GridGeometry::centred(0.16, 400, 400);
  EXPECT_DOUBLE_EQ(g.front_m, 32.0);
  EXPECT_DOUBLE_EQ(g.left_m, 32.0);
  EXPECT_EQ(g.egoCell(), (CellIndex{200, 200}));
  EXPECT_TRUE(g.validate().isOk());
}

TEST(GridGeometry, ForwardIsUpAndLeftIsLeft) {
  const GridGeometry g = GridGeometry::centred(0.16, 400, 400);
  const CellIndex ahead = g.cellOf({10.0, 0.0});
  const CellIndex left = g.cellOf({0.0, 10.0});
  EXPECT_LT(ahead.row, g.egoCell().row);  // forward = smaller row
  EXPECT_EQ(ahead.col, g.egoCell().col);
  EXPECT_LT(left.col, g.egoCell().col);  // left = smaller column
  EXPECT_EQ(g.cellOf({31.99, 31.99}), (CellIndex{0, 0}));
  EXPECT_EQ(g.cellOf({-31.99, -31.99}), (CellIndex{399, 399}));
  EXPECT_FALSE(g.contains(g.cellOf({32.01, 0.0})));
}

TEST(GridGeometry, CellCentreRoundTrips) {
  const GridGeometry g = GridGeometry::centred(0.32, 200, 100);
  for (int r : {0, 57, 199}) {
    for (int c : {0, 33, 99}) {
      EXPECT_EQ(g.cellOf(g.centreOf({r, c})), (CellIndex{r, c}));
    }
  }
  const Eigen::Vector2d p(3.3, -7.1);
  EXPECT_TRUE(g.fromCellCoords(g.toCellCoords(p)).isApprox(p));
}

TEST(GridGeometry, DirectionsMapToCellStepsAndBack) {
  const Eigen::Vector2d forward(1.0, 0.0);
  EXPECT_TRUE(GridGeometry::toCellDirection(forward).isApprox(Eigen::Vector2d(-1.0, 0.0)));
  const Eigen::Vector2d d(0.3, -0.8);
  EXPECT_TRUE(GridGeometry::fromCellDirection(GridGeometry::toCellDirection(d)).isApprox(d));
}

TEST(GridGeometry, ValidateNamesTheBadParameter) {
  GridGeometry g;
  g.resolution_m = 0.0;
  EXPECT_NE(g.validate().message().find("resolution_m"), std::string::npos);
  g = GridGeometry{};
  g.rows = -4;
  EXPECT_NE(g.validate().message().find("-4"), std::string::npos);
}

// Issue 16 item 7: a 20000 x 20000 grid passed and aborted at 10.5 GB, resolution_m: 1e-9 hung.
TEST(GridGeometry, ValidateBoundsTheCellCountAndTheResolution) {
  EXPECT_TRUE(GridGeometry::centred(0.16, 4096, 4096).validate().isOk());
  EXPECT_TRUE(GridGeometry::centred(0.01, 400, 400).validate().isOk());
  const Status big = GridGeometry::centred(0.16, 20000, 20000).validate();
  ASSERT_FALSE(big.isOk());
  EXPECT_NE(big.message().find("20000 x 20000"), std::string::npos) << big.message();
  EXPECT_NE(big.message().find("4096 x 4096"), std::string::npos) << big.message();
  EXPECT_FALSE(GridGeometry::centred(0.16, 4097, 4096).validate().isOk());
  const Status fine = GridGeometry::centred(1e-9, 400, 400).validate();
  ASSERT_FALSE(fine.isOk());
  EXPECT_NE(fine.message().find("resolution_m = 1e-09"), std::string::npos) << fine.message();
  EXPECT_NE(fine.message().find(">= 0.01"), std::string::npos) << fine.message();
}

TEST(Grid, StoresRowMajorValues) {
  Grid<int> grid(GridGeometry::centred(1.0, 3, 4), 7);
  EXPECT_EQ(grid.size(), 12u);
  grid.at(1, 2) = 5;
  EXPECT_EQ(grid.values()[1 * 4 + 2], 5);
  EXPECT_EQ(grid.at(CellIndex{0, 0}), 7);
}

}  // namespace
}  // namespace orfield::core
