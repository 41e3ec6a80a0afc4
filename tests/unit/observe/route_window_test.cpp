// Route window: causal localisation, DTW alignment, RDP and the U-turn cut.
#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "orfield/observe/route_window.hpp"
#include "reference_dtw.hpp"

namespace {

using namespace orfield::observe;
using orfield::core::Path;
using orfield::core::Pose2;

Path straightRoute(double length, double step = 0.5) {
  Path p;
  for (double s = 0; s <= length; s += step) p.points.push_back({s, 0.0});
  return p;
}

TEST(RouteWindow, RdpKeepsCornersAndDropsCollinearPoints) {
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i <= 20; ++i) pts.push_back({0.5 * i, 0.0});
  for (int i = 1; i <= 20; ++i) pts.push_back({10.0, 0.5 * i});
  const auto keep = rdpIndices(pts, 1.0);
  ASSERT_EQ(keep.size(), 3u);
  EXPECT_EQ(keep[1], 20u);
}

TEST(RouteWindow, CausalLocalisationIsMonotoneAndHeadingGated) {
  // An out-and-back route: the return leg passes the same places in the other direction.
  Path route = straightRoute(50);
  for (double s = 50; s >= 0; s -= 0.5) route.points.push_back({s, 2.0});
  CausalRouteLocaliser loc;
  const auto a = loc.update(route, {10.0, 0.0, 0.0});
  ASSERT_TRUE(a);
  EXPECT_NEAR(route.points[*a].x(), 10.0, 0.26);
  EXPECT_LT(*a, 101u);  // the outbound leg, not the return leg 2 m away
  // Driving back at x = 30 facing -x: only the return leg passes the gate.
  CausalRouteLocaliser back;
  const auto b = back.update(route, {30.0, 1.8, M_PI});
  ASSERT_TRUE(b);
  EXPECT_GT(*b, 101u);
  // Progress never goes backwards: a later pose behind the previous match keeps it.
  const auto c = loc.update(route, {5.0, 0.0, 0.0});
  ASSERT_TRUE(c);
  EXPECT_GE(*c, *a);
}

TEST(RouteWindow, DtwAlignsATrajectoryToTheRoute) {
  Path route = straightRoute(20, 1.0);
  Path traj;
  for (double s = 0; s <= 20; s += 2.0) traj.points.push_back({s, 0.5});
  const auto m = dtwAlign(traj, route);
  ASSERT_EQ(m.size(), traj.size());
  for (std::size_t i = 0; i < m.size(); ++i)
    EXPECT_NEAR(route.points[m[i]].x(), traj.points[i].x(), 1e-9);
}

TEST(RouteWindow, DtwMatchesTheStraightforwardReferenceOnRandomInput) {
  std::mt19937 rng(16);
  std::uniform_int_distribution<int> size(1, 60);
  std::normal_distribution<double> step(0.0, 1.0);
  std::uniform_int_distribution<int> grid(0, 3);  // integer coordinates: many exact ties
  for (int trial = 0; trial < 300; ++trial) {
    orfield::core::Path traj, route;
    const bool ties = trial % 2 == 1;
    Eigen::Vector2d p(0, 0), q(0, 0);
    for (int k = size(rng); k > 0; --k) {
      p += ties ? Eigen::Vector2d(grid(rng), grid(rng) - 1.5)
                : Eigen::Vector2d(step(rng), step(rng));
      traj.points.push_back(p);
    }
    for (int k = size(rng); k > 0; --k) {
      q += ties ? Eigen::Vector2d(grid(rng), grid(rng) - 1.5)
                : Eigen::Vector2d(step(rng), step(rng));
      route.points.push_back(q);
    }
    ASSERT_EQ(dtwAlign(traj, route), orfield::test::quadraticDtw(traj, route))
        << "trial " << trial << ": " << traj.size() << " x " << route.size();
  }
}

TEST(RouteWindow, KeepsTheSwathAndCutsAtAUTurn) {
  // 0 -> 60 m along x, then back along y = 0.8 (a hairpin at x = 60).
  Path route = straightRoute(60);
  for (double s = 60; s >= 0; s -= 0.5) route.points.push_back({s, 0.8});
  const std::size_t matched = 100;  // x = 50
  auto w = extractRouteWindow(route, matched, Pose2{50.0, 0.0, 0.0}, {});
  ASSERT_TRUE(w.hasValue()) << w.status().message();
  // Behind: back to x = 18 (32 m); ahead: cut at the hairpin (x = 60), not the return leg.
  EXPECT_NEAR(w->points.points.front().x(), 18.0 - 50.0, 0.51);
  for (const auto& p : w->points.points) EXPECT_LT(p.y(), 0.5);  // no return-leg point
  EXPECT_NEAR(w->points.points[w->matched].norm(), 0.0, 1e-9);
  EXPECT_FALSE(extractRouteWindow(route, 100000, Pose2{}, {}).hasValue());
}

}  // namespace
