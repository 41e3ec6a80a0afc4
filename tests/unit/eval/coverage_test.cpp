// Coverage of the online test against hand-computed values: the de-duplicated reference, points
// covered by the driven polyline's segments, the curve's radii, empty inputs and bad parameters.
#include "orfield/eval/coverage.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace orfield::eval {
namespace {

core::Path line(double x0, double y0, double x1, double y1) {
  core::Path p;
  p.points = {{x0, y0}, {x1, y1}};
  return p;
}

core::Path kept(const core::Path& reference, DedupParams params = {}) {
  auto k = deduplicateReference(reference, params);
  EXPECT_TRUE(k) << k.status().toString();
  return k ? *k : core::Path{};
}

TEST(Coverage, StraightReferenceOffsetBy1_5mIsUncoveredAt1mAndCoveredAt2m) {
  const core::Path points = kept(line(0, 0, 10, 0));
  ASSERT_EQ(points.size(), 11u);  // x = 0, 1, ..., 10
  const core::Path driven = line(0, 1.5, 10, 1.5);
  EXPECT_DOUBLE_EQ(coverageAt(points, driven, 1.0), 0.0);
  EXPECT_DOUBLE_EQ(coverageAt(points, driven, 1.5), 1.0);  // the boundary counts
  EXPECT_DOUBLE_EQ(coverageAt(points, driven, 2.0), 1.0);
}

TEST(Coverage, HalfDrivenReferenceCoversHalfWithinTheSpacingTolerance) {
  const core::Path points = kept(line(0, 0, 100, 0));
  ASSERT_EQ(points.size(), 101u);
  // Driven to x = 49.5: at r = 2 the points x = 0..51 are covered (51 <= 51.5 < 52): 52 of 101.
  const double c = coverageAt(points, line(0, 0, 49.5, 0), 2.0);
  EXPECT_DOUBLE_EQ(c, 52.0 / 101.0);
  // Half the length, give or take r / spacing + 1 points.
  EXPECT_NEAR(c, 0.5, (2.0 / 1.0 + 1.0) / 101.0);
}

TEST(Coverage, OutAndBackReferenceDeduplicatesToTheOneWayPoints) {
  // Into a dead end 10 m long on one lane, back on the other lane 0.5 m beside it.
  core::Path reference;
  reference.points = {{0, 0}, {10, 0}, {10, 0.5}, {0, 0.5}};
  const core::Path points = kept(reference);
  // Out: x = 0..10 (11 points); every way-back point (9.5, 0.5), ..., (0.5, 0.5), (0, 0.5) lies
  // within 0.71 m of an outbound one and is dropped.
  ASSERT_EQ(points.size(), 11u);
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_NEAR(points.points[i].x(), static_cast<double>(i), 1e-9);
    EXPECT_NEAR(points.points[i].y(), 0.0, 1e-9);
  }
  // Driving only the way in covers the whole collection.
  EXPECT_DOUBLE_EQ(coverageAt(points, line(0, 0, 10, 0), 2.0), 1.0);
}

TEST(Coverage, ExactlyRetracedReferenceKeepsEachPointOnce) {
  core::Path reference;
  reference.points = {{0, 0}, {0, 20}, {0, 0}};
  EXPECT_EQ(kept(reference).size(), 21u);
  // A coarser spacing with a larger radius: points every 2 m, 11 of them.
  EXPECT_EQ(kept(reference, {2.0, 1.5}).size(), 11u);
}

TEST(Coverage, SegmentPassingCloseCoversAPointFarFromItsVertices) {
  core::Path points;
  points.points = {{5, 0}};
  // Vertices 5.1 m away, the segment 1 m away.
  EXPECT_DOUBLE_EQ(coverageAt(points, line(0, 1, 10, 1), 2.0), 1.0);
  EXPECT_DOUBLE_EQ(coverageAt(points, line(0, 3, 10, 3), 2.0), 0.0);
  // A long diagonal segment far from the origin still lands in the right cells.
  points.points = {{500, 500}};
  EXPECT_DOUBLE_EQ(coverageAt(points, line(0, 1, 1000, 1001), 1.0), 1.0);
}

TEST(Coverage, NonFinitePointBreaksTheDrivenPolyline) {
  core::Path points;
  points.points = {{5, 0}};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  core::Path driven;
  driven.points = {{0, 0}, {nan, nan}, {10, 0}};  // a jump, not a drive through (5, 0)
  EXPECT_DOUBLE_EQ(coverageAt(points, driven, 2.0), 0.0);
  driven.points = {{4, 1}, {nan, nan}};  // a lone point counts as a point
  EXPECT_DOUBLE_EQ(coverageAt(points, driven, 2.0), 1.0);
}

TEST(Coverage, EmptyInputsCoverNothing) {
  const core::Path points = kept(line(0, 0, 10, 0));
  EXPECT_DOUBLE_EQ(coverageAt(points, core::Path{}, 5.0), 0.0);
  EXPECT_DOUBLE_EQ(coverageAt(core::Path{}, line(0, 0, 10, 0), 5.0), 0.0);
  EXPECT_TRUE(kept(core::Path{}).empty());
  auto curve = coverageCurve(core::Path{}, core::Path{});
  ASSERT_TRUE(curve);
  EXPECT_EQ(curve->size(), 31u);
  for (double c : *curve) EXPECT_EQ(c, 0.0);
}

TEST(Coverage, CurveHas31RadiiFrom2To5mWithExactEnds) {
  auto radii = coverageRadii();
  ASSERT_TRUE(radii);
  ASSERT_EQ(radii->size(), 31u);
  EXPECT_EQ(radii->front(), 2.0);
  EXPECT_EQ(radii->back(), 5.0);
  EXPECT_NEAR((*radii)[10], 3.0, 1e-12);
  // Driven 3.05 m beside the reference: uncovered up to r = 3.0, covered from r = 3.1.
  const core::Path points = kept(line(0, 0, 10, 0));
  auto curve = coverageCurve(points, line(0, 3.05, 10, 3.05));
  ASSERT_TRUE(curve);
  ASSERT_EQ(curve->size(), 31u);
  for (std::size_t i = 0; i < curve->size(); ++i) {
    EXPECT_EQ((*curve)[i], i <= 10 ? 0.0 : 1.0) << "r = " << (*radii)[i];
  }
}

TEST(Coverage, LongReferenceAgainstItselfIsFullyCovered) {
  // A 5.1 km zigzag (50 legs of 102 m) driven as is: a point a metre, fewer near the sharp turns
  // where the legs come closer than 1 m.
  core::Path reference;
  for (int i = 0; i <= 50; ++i) reference.points.emplace_back(i % 2 == 0 ? 0.0 : 100.0, 20.0 * i);
  const core::Path points = kept(reference);
  EXPECT_GT(points.size(), 4900u);
  EXPECT_LE(points.size(), 5101u);
  auto curve = coverageCurve(points, reference);
  ASSERT_TRUE(curve);
  EXPECT_DOUBLE_EQ(curve->front(), 1.0);
}

TEST(Coverage, InvalidParametersAreErrorsNamingTheKey) {
  auto a = deduplicateReference(line(0, 0, 1, 0), {0.0, 1.0});
  ASSERT_FALSE(a);
  EXPECT_NE(a.status().message().find("spacing_m"), std::string::npos);
  auto b = deduplicateReference(line(0, 0, 1, 0), {std::nan(""), 1.0});
  ASSERT_FALSE(b);
  EXPECT_NE(b.status().message().find("spacing_m"), std::string::npos);
  auto c = deduplicateReference(line(0, 0, 1, 0), {1.0, -1.0});
  ASSERT_FALSE(c);
  EXPECT_NE(c.status().message().find("dedup_radius_m"), std::string::npos);
  EXPECT_FALSE(coverageRadii(2.0, 5.0, 0.0));
  EXPECT_FALSE(coverageRadii(5.0, 2.0, 0.1));
  EXPECT_FALSE(coverageRadii(-1.0, 2.0, 0.1));
}

}  // namespace
}  // namespace orfield::eval
