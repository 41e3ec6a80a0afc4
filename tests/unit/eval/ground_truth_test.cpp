#include "orfield/eval/ground_truth.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace orfield::eval {
namespace {

std::vector<core::Pose2> straightDrive(int n, double step = 1.0) {
  std::vector<core::Pose2> poses;
  for (int i = 0; i < n; ++i) poses.push_back({i * step, 5.0, 0.0});
  return poses;
}

TEST(GroundTruth, FutureStartsAtTheEgoAndStaysInsideTheWindow) {
  const auto poses = straightDrive(100);
  const core::Path f = futureTrajectory(poses, 10);
  ASSERT_FALSE(f.empty());
  EXPECT_TRUE(f.points.front().isZero());
  EXPECT_NEAR(f.points.back().x(), 31.0, 1e-9);  // |x| < 32
  EXPECT_EQ(f.size(), 32u);
}

TEST(GroundTruth, FutureIsExpressedInTheEgoFrame) {
  std::vector<core::Pose2> poses;
  for (int i = 0; i < 20; ++i)
    poses.push_back({0.0, static_cast<double>(i), M_PI / 2});  // driving north
  const core::Path f = futureTrajectory(poses, 0);
  ASSERT_GE(f.size(), 2u);
  EXPECT_NEAR(f.points[1].x(), 1.0, 1e-9);  // ahead
  EXPECT_NEAR(f.points[1].y(), 0.0, 1e-9);
}

TEST(GroundTruth, FutureIsCutAtAUTurn) {
  std::vector<core::Pose2> poses;
  for (int i = 0; i <= 10; ++i) poses.push_back({static_cast<double>(i), 0.0, 0.0});
  for (int i = 1; i <= 10; ++i) poses.push_back({10.0 - i, 0.3, M_PI});  // hairpin back
  const core::Path f = futureTrajectory(poses, 0);
  EXPECT_NEAR(f.points.back().x(), 10.0, 0.5);
  EXPECT_LE(f.size(), 12u);
}

TEST(GroundTruth, OutOfRangeIndexGivesNothing) {
  EXPECT_TRUE(futureTrajectory(straightDrive(3), 7).empty());
}

}  // namespace
}  // namespace orfield::eval
