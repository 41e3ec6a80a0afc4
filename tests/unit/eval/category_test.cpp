#include "orfield/eval/category.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace orfield::eval {
namespace {

// Straight for 15 m along +x, then an arc of `turn` radians with radius 6 m, then 15 m straight.
core::Path road(double turn) {
  core::Path p;
  for (double x = -10.0; x < 5.0; x += 0.5) p.points.emplace_back(x, 0.0);
  const double radius = 6.0, sign = turn >= 0 ? 1.0 : -1.0;
  const int steps = 40;
  for (int i = 0; i <= steps; ++i) {
    const double a = turn * i / steps;
    p.points.emplace_back(5.0 + radius * std::sin(std::abs(a)),
                          sign * radius * (1.0 - std::cos(a)));
  }
  const Eigen::Vector2d end = p.points.back(), dir(std::cos(turn), std::sin(turn));
  for (double s = 0.5; s <= 15.0; s += 0.5) p.points.push_back(end + s * dir);
  return p;
}

TEST(Category, HeadingChangeThresholdsFollowTheReference) {
  EXPECT_EQ(categorizeHeadingChange(0.3), Category::kKeepStraight);
  EXPECT_EQ(categorizeHeadingChange(M_PI / 2), Category::kTurnLeft);
  EXPECT_EQ(categorizeHeadingChange(-M_PI / 2), Category::kTurnRight);
  EXPECT_EQ(categorizeHeadingChange(0.9 * M_PI), Category::kUTurnLeft);
  EXPECT_EQ(categorizeHeadingChange(-0.9 * M_PI), Category::kUTurnRight);
}

TEST(Category, RoutesAreClassifiedByTheirTurn) {
  EXPECT_EQ(categorizeRoute(road(0.0), 20), Category::kKeepStraight);
  EXPECT_EQ(categorizeRoute(road(M_PI / 2), 20), Category::kTurnLeft);
  EXPECT_EQ(categorizeRoute(road(-M_PI / 2), 20), Category::kTurnRight);
  EXPECT_EQ(categorizeRoute(road(0.95 * M_PI), 20), Category::kUTurnLeft);
  EXPECT_EQ(categoryName(Category::kUTurnRight), "uturn_right");
}

TEST(Category, DegenerateRoutesKeepStraight) {
  EXPECT_EQ(categorizeRoute(core::Path{}, 0), Category::kKeepStraight);
}

TEST(Category, AnObservationIsNamedByItsRouteWindowAtTheMatchedPoint) {
  core::Observation obs;
  EXPECT_EQ(observationCategory(obs), "unknown");  // no route window
  obs.route_window = road(-M_PI / 2);
  obs.route_matched = 20;
  EXPECT_EQ(observationCategory(obs), "turn_right");
  obs.route_window = road(0.95 * M_PI);
  EXPECT_EQ(observationCategory(obs), "uturn_left");
}

}  // namespace
}  // namespace orfield::eval
