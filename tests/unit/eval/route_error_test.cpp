#include "orfield/eval/route_error.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace orfield::eval {
namespace {

// Poses every 1 m along +x from x = 0 to x = n - 1, heading +x.
std::vector<core::Pose2> straightDrive(int n) {
  std::vector<core::Pose2> poses;
  for (int i = 0; i < n; ++i) poses.push_back({static_cast<double>(i), 0.0, 0.0});
  return poses;
}

core::Path line(double x0, double y0, double x1, double y1, double step = 0.5) {
  core::Path p;
  const double len = std::hypot(x1 - x0, y1 - y0);
  const int n = static_cast<int>(std::round(len / step));
  for (int i = 0; i <= n; ++i) {
    const double t = static_cast<double>(i) / n;
    p.points.emplace_back(x0 + t * (x1 - x0), y0 + t * (y1 - y0));
  }
  return p;
}

TEST(RouteError, AParallelRouteHasItsOffsetAsLateralErrorAndNoHeadingError) {
  const auto r = measureRouteError(straightDrive(100), line(-20, 3.0, 150, 3.0));
  ASSERT_TRUE(r) << r.status().message();
  EXPECT_NEAR(r->abs_lateral_m.mean, 3.0, 1e-9);
  EXPECT_NEAR(r->signed_lateral_m.median, 3.0, 1e-9);  // route to the left: positive
  EXPECT_NEAR(r->abs_heading_deg.max, 0.0, 1e-9);
  EXPECT_NEAR(r->target_offset_m.mean, 3.0, 1e-9);
  EXPECT_NEAR(r->drift_m.max, 0.0, 1e-9);
  EXPECT_EQ(r->gap_frames, 0u);
  // The last 30 m of the drive have no pose 30 m ahead.
  EXPECT_EQ(r->target_offset_m.n, 100u - 30u);
}

TEST(RouteError, ARouteToTheRightIsNegative) {
  const auto r = measureRouteError(straightDrive(50), line(-20, -2.0, 100, -2.0));
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->signed_lateral_m.mean, -2.0, 1e-9);
}

TEST(RouteError, ARotatedRouteGivesHeadingErrorAndGrowingOffsets) {
  // The route crosses the drive at x = 0 at 5 degrees to the left.
  const double a = 5.0 * M_PI / 180.0;
  const auto r = measureRouteError(straightDrive(100), line(-10 * std::cos(a), -10 * std::sin(a),
                                                            200 * std::cos(a), 200 * std::sin(a)));
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->abs_heading_deg.median, 5.0, 1e-6);
  EXPECT_NEAR(r->frames[0].heading_deg, 5.0, 1e-6);
  // 30 m further along the route the target lies about 30 sin 5 deg = 2.6 m off the drive.
  EXPECT_NEAR(r->frames[0].target_offset_m, 30.0 * std::sin(a), 0.05);
  EXPECT_NEAR(r->frames[0].drift_m, 30.0 * std::tan(a) * std::cos(a), 0.1);
}

TEST(RouteError, PosesFarFromTheRouteAreCountedAsOneGap) {
  // The route covers x in [0, 40] and [70, 100]; between, it takes another street 30 m away.
  core::Path route = line(0, 0, 40, 0);
  for (const auto& p : line(40, 30, 70, 30).points) route.points.push_back(p);
  for (const auto& p : line(70, 0, 100, 0).points) route.points.push_back(p);
  const auto r = measureRouteError(straightDrive(100), route);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->gap_runs, 1u);
  // The connectors at x = 40 and x = 70 are within 10 m of x in [40, 50] and [60, 70].
  EXPECT_EQ(r->gap_frames, 9u);
  EXPECT_NEAR(r->gap_fraction, static_cast<double>(r->gap_frames) / 100.0, 1e-12);
  EXPECT_NEAR(r->abs_lateral_m.max, 0.0, 1e-9);  // the frames outside the gap are on the route
}

TEST(RouteError, AnOutAndBackRouteMatchesTheLegOfTheHeading) {
  // Out along y = +1.5, back along y = -1.5 (right-hand traffic on a two-lane street).
  core::Path route = line(0, 1.5, 50, 1.5);
  for (const auto& p : line(50, -1.5, 0, -1.5).points) route.points.push_back(p);
  std::vector<core::Pose2> poses;
  for (int i = 0; i <= 45; ++i) poses.push_back({static_cast<double>(i), 0.0, 0.0});
  for (int i = 45; i >= 5; --i) poses.push_back({static_cast<double>(i), 0.0, M_PI});
  const auto r = measureRouteError(poses, route);
  ASSERT_TRUE(r);
  // Both legs lie 1.5 m to the vehicle's left.
  EXPECT_NEAR(r->signed_lateral_m.mean, 1.5, 1e-9);
  EXPECT_NEAR(r->abs_heading_deg.max, 0.0, 1e-9);
}

TEST(RouteError, StatsUseNearestRankPercentilesAndSkipNaN) {
  std::vector<double> v;
  for (int i = 1; i <= 10; ++i) v.push_back(i);
  v.push_back(std::nan(""));
  const RouteErrorStats s = routeErrorStats(v);
  EXPECT_EQ(s.n, 10u);
  EXPECT_DOUBLE_EQ(s.mean, 5.5);
  EXPECT_DOUBLE_EQ(s.median, 5.5);
  EXPECT_DOUBLE_EQ(s.p90, 9.0);
  EXPECT_DOUBLE_EQ(s.max, 10.0);
}

TEST(RouteError, BadInputsAreErrorsNamingTheProblem) {
  EXPECT_FALSE(measureRouteError({}, line(0, 0, 10, 0)));
  core::Path one;
  one.points.emplace_back(0, 0);
  EXPECT_FALSE(measureRouteError(straightDrive(3), one));
  RouteErrorParams p;
  p.lookahead_m = -1;
  const auto r = measureRouteError(straightDrive(3), line(0, 0, 10, 0), p);
  ASSERT_FALSE(r);
  EXPECT_NE(r.status().message().find("lookahead_m"), std::string::npos);
}

TEST(RouteError, JsonAndTableNameTheQuantities) {
  const auto r = measureRouteError(straightDrive(60), line(-20, 3.0, 150, 3.0));
  ASSERT_TRUE(r);
  const std::string json = formatRouteErrorJson(*r, true);
  EXPECT_NE(json.find("\"abs_lateral_m\""), std::string::npos);
  EXPECT_NE(json.find("\"per_frame\""), std::string::npos);
  EXPECT_NE(formatRouteErrorTable(*r, "t").find("heading error"), std::string::npos);
}

}  // namespace
}  // namespace orfield::eval
