#include "orfield/core/path.hpp"

namespace orfield::core {

double Path::lengthM() const {
  double length = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).norm();
  return length;
}

Path resampleByArcLength(const Path& path, double step_m) {
  Path out;
  if (path.points.empty() || !(step_m > 0.0)) return out;
  out.points.push_back(path.points.front());
  double carried = 0.0;  // arc length since the last emitted point
  for (std::size_t i = 1; i < path.points.size(); ++i) {
    const Eigen::Vector2d a = path.points[i - 1], b = path.points[i];
    const double seg = (b - a).norm();
    double s = step_m - carried;  // position of the next point on this segment
    while (s <= seg) {
      out.points.push_back(a + (b - a) * (s / seg));
      s += step_m;
    }
    carried = seg - (s - step_m);
  }
  if ((out.points.back() - path.points.back()).norm() > 1e-9)
    out.points.push_back(path.points.back());
  return out;
}

Path Trajectory::toPath() const {
  Path p;
  p.points.reserve(poses.size());
  for (const Pose2& pose : poses) p.points.push_back(pose.translation());
  return p;
}

}  // namespace orfield::core
