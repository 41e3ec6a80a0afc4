// Curves and the initial field: the paper's quadratic, the piecewise cubic, distance map clipping.
#include <gtest/gtest.h>

#include "orfield/observe/curve.hpp"
#include "orfield/observe/initial_field.hpp"

namespace {

using namespace orfield::observe;

orfield::core::Path sBend() {
  orfield::core::Path p;
  for (double x = -20; x <= 20; x += 0.5) p.points.push_back({x, 4.0 * std::tanh(x / 4.0)});
  return p;
}

TEST(Curve, PaperQuadraticUsesTheFarthestRoutePointAsControl) {
  orfield::core::Path route{{{0, 0}, {5, 4}, {10, 0}}};
  auto c = fitCurve(route, {});
  ASSERT_TRUE(c.hasValue());
  EXPECT_EQ(c->points.size(), 101u);
  ASSERT_EQ(c->controls.size(), 3u);
  EXPECT_EQ(c->controls[1], Eigen::Vector2d(5, 4));
  EXPECT_NEAR(c->points[50].y(), 2.0, 1e-9);  // half-way to P1
}

TEST(Curve, PiecewiseCubicFollowsAnSBendTheQuadraticCannot) {
  const auto route = sBend();
  CurveParams cubic;
  cubic.kind = CurveKind::kPiecewiseCubic;
  auto q = fitCurve(route, {});
  auto c = fitCurve(route, cubic);
  ASSERT_TRUE(q && c);
  auto worst = [&](const SampledCurve& s) {
    double w = 0;
    for (const auto& p : route.points) {
      double best = 1e9;
      for (const auto& x : s.points) best = std::min(best, (x - p).norm());
      w = std::max(w, best);
    }
    return w;
  };
  EXPECT_LT(worst(*c), 1.0);
  EXPECT_GT(worst(*q), 2.0);
  EXPECT_FALSE(parseCurveKind("cubic").hasValue());
}

TEST(InitialField, DistanceMapIsClippedByDefaultAndUnclippedOnRequest) {
  const auto g = orfield::core::GridGeometry::centred(0.16, 400, 400);
  orfield::core::Path route{{{-30, 30}, {30, 30}}};  // along the left edge
  auto c = fitCurve(route, {});
  ASSERT_TRUE(c);
  orfield::core::OrField f;
  orfield::core::Grid<float> d, du;
  initialFieldFromCurve(*c, g, {}, &f, &d);
  initialFieldFromCurve(*c, g, {.clip_distance = false}, nullptr, &du);
  const auto far = g.cellOf({0, -31});  // 61 m from the curve
  EXPECT_FLOAT_EQ(d.at(far), 0.f);
  EXPECT_NEAR(du.at(far), 1.0 - 61.0 / 32.0, 0.02);
  EXPECT_NEAR(d.at(g.cellOf({0, 30})), 1.0, 0.01);
  EXPECT_NEAR(f.at(far).x(), 1.0, 1e-6);
}

}  // namespace
