#include "orfield/core/pose.hpp"

namespace orfield::core {

double wrapAngle(double a) {
  a = std::remainder(a, 2.0 * M_PI);  // in [-pi, pi]
  return a <= -M_PI ? a + 2.0 * M_PI : a;
}

Pose2 Pose2::inverse() const {
  const Eigen::Vector2d t = -(rotation().transpose() * translation());
  return {t.x(), t.y(), wrapAngle(-yaw)};
}

Pose2 Pose2::operator*(const Pose2& other) const {
  const Eigen::Vector2d t = transform(other.translation());
  return {t.x(), t.y(), wrapAngle(yaw + other.yaw)};
}

Pose2 toPose2(const Pose3& pose) {
  const Eigen::Vector3d x_axis = pose.linear().col(0);
  return {pose.translation().x(), pose.translation().y(), std::atan2(x_axis.y(), x_axis.x())};
}

Pose3 toPose3(const Pose2& pose) {
  Pose3 out = Pose3::Identity();
  out.linear() = Eigen::AngleAxisd(pose.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  out.translation() = Eigen::Vector3d(pose.x, pose.y, 0.0);
  return out;
}

}  // namespace orfield::core
