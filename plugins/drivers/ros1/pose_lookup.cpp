// Pose at a stamp from tf2 or an odometry track (see pose_lookup.hpp).
#include "pose_lookup.hpp"

#include <tf2/exceptions.h>

#include <algorithm>
#include <cmath>

namespace orfield::ros1 {

Eigen::Isometry3d toEigen(const geometry_msgs::Transform& t) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = Eigen::Quaterniond(t.rotation.w, t.rotation.x, t.rotation.y, t.rotation.z)
                     .normalized()
                     .toRotationMatrix();
  out.translation() = Eigen::Vector3d(t.translation.x, t.translation.y, t.translation.z);
  return out;
}

Eigen::Isometry3d toEigen(const geometry_msgs::Pose& p) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() =
      Eigen::Quaterniond(p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z)
          .normalized()
          .toRotationMatrix();
  out.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return out;
}

geometry_msgs::Pose toPoseMsg(const Eigen::Isometry3d& pose) {
  geometry_msgs::Pose p;
  const Eigen::Quaterniond q(pose.rotation());
  p.position.x = pose.translation().x();
  p.position.y = pose.translation().y();
  p.position.z = pose.translation().z();
  p.orientation.w = q.w();
  p.orientation.x = q.x();
  p.orientation.y = q.y();
  p.orientation.z = q.z();
  return p;
}

std::string lookupTf(const tf2::BufferCore& buffer, const std::string& target,
                     const std::string& source, const ros::Time& stamp, Eigen::Isometry3d* out) {
  if (target == source) {
    *out = Eigen::Isometry3d::Identity();
    return {};
  }
  try {
    const auto t = buffer.lookupTransform(target, source, stamp);
    *out = toEigen(t.transform);
    return {};
  } catch (const tf2::TransformException& e) {
    return "tf " + target + " <- " + source + " at t = " + std::to_string(stamp.toSec()) + ": " +
           e.what();
  }
}

std::string interpolatePose(const std::vector<StampedPose>& track, double stamp_s,
                            double tolerance_s, Eigen::Isometry3d* out) {
  if (track.empty()) return "no odometry received";
  auto hi = std::lower_bound(track.begin(), track.end(), stamp_s,
                             [](const StampedPose& p, double t) { return p.stamp_s < t; });
  if (hi == track.end() || hi == track.begin()) {
    const StampedPose& nearest = hi == track.end() ? track.back() : track.front();
    const double gap = std::abs(nearest.stamp_s - stamp_s);
    if (gap > tolerance_s) {
      return "odometry " + std::to_string(gap) +
             " s away from the scan at t = " + std::to_string(stamp_s) +
             " (pose_tolerance_s = " + std::to_string(tolerance_s) + ")";
    }
    *out = nearest.pose;
    return {};
  }
  const StampedPose& a = *(hi - 1);
  const StampedPose& b = *hi;
  const double span = b.stamp_s - a.stamp_s;
  const double w = span > 0.0 ? (stamp_s - a.stamp_s) / span : 0.0;
  const Eigen::Quaterniond qa(a.pose.rotation()), qb(b.pose.rotation());
  *out = Eigen::Isometry3d::Identity();
  out->linear() = qa.slerp(w, qb).toRotationMatrix();
  out->translation() = (1.0 - w) * a.pose.translation() + w * b.pose.translation();
  if (w == 0.0) *out = a.pose;
  return {};
}

}  // namespace orfield::ros1
