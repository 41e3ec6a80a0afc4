#include "orfield/core/path.hpp"

#include <gtest/gtest.h>

namespace orfield::core {
namespace {

TEST(Path, LengthSumsSegments) {
  Path p;
  p.points = {{0, 0}, {3, 0}, {3, 4}};
  EXPECT_DOUBLE_EQ(p.lengthM(), 7.0);
}

TEST(Path, ResampleKeepsEndsAndSpacing) {
  Path p;
  p.points = {{0, 0}, {1.2, 0}, {1.2, 2.0}};
  const Path r = resampleByArcLength(p, 0.5);
  ASSERT_EQ(r.size(), 8u);  // 0, .5, 1, 1.5, 2, 2.5, 3, end (3.2)
  EXPECT_TRUE(r.points.front().isApprox(p.points.front()));
  EXPECT_TRUE(r.points.back().isApprox(p.points.back()));
  for (std::size_t i = 1; i + 1 < r.size(); ++i) {
    Path piece;
    piece.points = {r.points[i - 1], r.points[i]};
    EXPECT_LE(piece.lengthM(), 0.5 + 1e-9);
  }
  EXPECT_TRUE(r.points[3].isApprox(Eigen::Vector2d(1.2, 0.3)));
}

TEST(Path, ResampleOfNothingIsNothing) {
  EXPECT_TRUE(resampleByArcLength(Path{}, 0.5).empty());
  Path p;
  p.points = {{0, 0}, {1, 0}};
  EXPECT_TRUE(resampleByArcLength(p, 0.0).empty());
}

}  // namespace
}  // namespace orfield::core
