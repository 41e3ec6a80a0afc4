// Route-to-trajectory sanity (issue 16 item 8): the distance and direction of a route against
// the driven trajectory, and the error and warning texts the runners give.
#include "orfield/observe/route_fit.hpp"

#include <gtest/gtest.h>

namespace orfield::observe {
namespace {

core::Path line(double x0, double x1, double y, int n) {
  core::Path p;
  for (int i = 0; i < n; ++i) p.points.emplace_back(x0 + (x1 - x0) * i / (n - 1), y);
  return p;
}

TEST(RouteFitTest, ARouteOnTheTrajectoryFitsAndRunsTheSameWay) {
  const RouteFit fit = assessRouteFit(line(0, 100, 0.0, 200), line(-10, 150, 3.0, 321));
  EXPECT_EQ(fit.samples, 200u);
  EXPECT_NEAR(fit.median_distance_m, 3.0, 1e-9);
  EXPECT_NEAR(fit.direction_cos, 1.0, 1e-9);
  EXPECT_TRUE(checkRouteDistance(fit, "sequence 00").isOk());
  EXPECT_FALSE(routeDirectionWarning(fit, "sequence 00"));
}

TEST(RouteFitTest, ARouteTranslated5KmIsAnErrorNamingTheDistanceAndTheThreshold) {
  core::Path route = line(-10, 150, 0.0, 321);
  for (auto& p : route.points) p += Eigen::Vector2d(3000.0, 4000.0);
  const RouteFit fit = assessRouteFit(line(0, 100, 0.0, 200), route);
  EXPECT_GT(fit.median_distance_m, 4900.0);
  const core::Status st = checkRouteDistance(fit, "sequence 08");
  ASSERT_FALSE(st.isOk());
  EXPECT_NE(st.message().find("sequence 08: the route lies a median 49"), std::string::npos)
      << st.message();
  EXPECT_NE(st.message().find("more than 50 m"), std::string::npos) << st.message();
  // 40 m off is a poor route, not a foreign one.
  EXPECT_TRUE(
      checkRouteDistance(assessRouteFit(line(0, 100, 0.0, 200), line(0, 100, 40.0, 201)), "s")
          .isOk());
}

TEST(RouteFitTest, AReversedRouteIsWarnedAboutNamingTheCosine) {
  const RouteFit fit = assessRouteFit(line(0, 100, 0.0, 200), line(150, -10, 1.0, 321));
  EXPECT_NEAR(fit.direction_cos, -1.0, 1e-9);
  EXPECT_TRUE(checkRouteDistance(fit, "s").isOk());
  const auto warning = routeDirectionWarning(fit, "sequence 05");
  ASSERT_TRUE(warning);
  EXPECT_NE(warning->find("sequence 05: the route runs against the driving direction (mean "
                          "cosine -1.00 over 100 m driven"),
            std::string::npos)
      << *warning;
  // A vehicle that has not moved has no direction to contradict.
  EXPECT_FALSE(
      routeDirectionWarning(assessRouteFit(line(0, 1, 0.0, 10), line(150, -10, 0, 3)), "s"));
}

TEST(RouteFitTest, EmptyInputsMeasureNothing) {
  EXPECT_EQ(assessRouteFit(core::Path{}, line(0, 1, 0, 2)).samples, 0u);
  EXPECT_EQ(assessRouteFit(line(0, 1, 0, 2), core::Path{}).samples, 0u);
  EXPECT_TRUE(checkRouteDistance(RouteFit{}, "s").isOk());
}

}  // namespace
}  // namespace orfield::observe
