#include "orfield/core/pose.hpp"

#include <gtest/gtest.h>

namespace orfield::core {
namespace {

TEST(Pose2, ComposeWithInverseIsIdentity) {
  const Pose2 p{1.0, -2.0, 0.7};
  const Pose2 id = p * p.inverse();
  EXPECT_NEAR(id.x, 0.0, 1e-12);
  EXPECT_NEAR(id.y, 0.0, 1e-12);
  EXPECT_NEAR(id.yaw, 0.0, 1e-12);
}

TEST(Pose2, TransformRotatesThenTranslates) {
  const Pose2 p{1.0, 0.0, M_PI / 2};
  EXPECT_TRUE(p.transform({1.0, 0.0}).isApprox(Eigen::Vector2d(1.0, 1.0)));
}

TEST(Pose2, WrapAngleStaysInHalfOpenInterval) {
  EXPECT_NEAR(wrapAngle(3 * M_PI), M_PI, 1e-12);
  EXPECT_NEAR(wrapAngle(-M_PI), M_PI, 1e-12);
  EXPECT_NEAR(wrapAngle(0.25), 0.25, 1e-12);
}

TEST(Pose3, PlanarPartRoundTrips) {
  const Pose2 p{4.0, 5.0, -2.0};
  const Pose2 q = toPose2(toPose3(p));
  EXPECT_NEAR(q.x, 4.0, 1e-12);
  EXPECT_NEAR(q.y, 5.0, 1e-12);
  EXPECT_NEAR(q.yaw, -2.0, 1e-12);
}

}  // namespace
}  // namespace orfield::core
