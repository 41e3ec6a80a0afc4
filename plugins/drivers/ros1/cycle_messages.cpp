// Cycle messages (see cycle_messages.hpp).
#include "cycle_messages.hpp"

#include <nlohmann/json.hpp>

namespace orfield::ros1 {

std::vector<Eigen::Vector3d> pathPoses(const core::Trajectory& path, const core::Pose2& to_out) {
  std::vector<Eigen::Vector3d> out;
  out.reserve(path.poses.size());
  for (const core::Pose2& p : path.poses) {
    const core::Pose2 q = to_out * p;
    out.emplace_back(q.x, q.y, q.yaw);
  }
  return out;
}

std::vector<Arrow> fieldArrows(const core::OrField& field, const core::Pose2& to_out, int stride,
                               double min_strength) {
  std::vector<Arrow> out;
  const core::GridGeometry& g = field.geometry();
  const Eigen::Matrix2d r = to_out.rotation();
  for (int row = stride / 2; row < g.rows; row += stride) {
    for (int col = stride / 2; col < g.cols; col += stride) {
      const core::CellIndex c{row, col};
      const Eigen::Vector2f v = field.at(c);
      const double s = v.norm();
      if (!(s >= min_strength) || s <= 0.0) continue;
      Arrow a;
      a.tail = to_out.transform(g.centreOf(c));
      a.direction = r * (v.cast<double>() / s);
      a.strength = std::min(1.0, s);
      out.push_back(a);
    }
  }
  return out;
}

GridMsg freeSpaceGrid(const core::Grid<std::uint8_t>& free, const core::Pose2& to_out) {
  const core::GridGeometry& g = free.geometry();
  GridMsg m;
  m.resolution_m = g.resolution_m;
  m.width = g.rows;   // along x (forward): rows reversed
  m.height = g.cols;  // along y (left): cols reversed
  const Eigen::Vector2d corner =
      g.centreOf({g.rows - 1, g.cols - 1}) - Eigen::Vector2d(0.5, 0.5) * g.resolution_m;
  const core::Pose2 origin = to_out * core::Pose2{corner.x(), corner.y(), 0.0};
  m.origin = Eigen::Translation3d(origin.x, origin.y, 0.0) *
             Eigen::AngleAxisd(origin.yaw, Eigen::Vector3d::UnitZ());
  m.data.assign(static_cast<std::size_t>(m.width) * m.height, 100);
  for (int iy = 0; iy < m.height; ++iy) {
    for (int ix = 0; ix < m.width; ++ix) {
      const core::CellIndex c{g.rows - 1 - ix, g.cols - 1 - iy};
      if (free.at(c) != 0) m.data[static_cast<std::size_t>(iy) * m.width + ix] = 0;
    }
  }
  return m;
}

std::string statusJson(const plugin::CycleReport& report, const StatusCounters& counters) {
  nlohmann::json j;
  j["method"] = report.method;
  j["frame_index"] = report.frame_index;
  j["stamp_s"] = report.stamp_s;
  j["cycle_ms"] = report.cycle_ms;
  j["late"] = report.late;
  j["late_cycles"] = report.late_cycles;
  j["path_points"] = report.path ? static_cast<std::int64_t>(report.path->poses.size()) : -1;
  j["stop_reason"] = report.stop_reason;
  j["last_error"] = report.last_error;
  j["scans_received"] = counters.scans_received;
  j["dropped_scans"] = counters.dropped_scans;
  j["dropped_nonfinite_points"] = counters.dropped_nonfinite;
  j["rejected_scans"] = counters.rejected;
  j["last_driver_error"] = counters.last_driver_error;
  if (counters.gps_route) {
    j["route_registration"] = {{"fixes", counters.gps_fixes},
                               {"travel_m", counters.gps_travel_m},
                               {"median_residual_m", counters.route_residual_m},
                               {"error", counters.route_registration_error}};
  }
  return j.dump();
}

}  // namespace orfield::ros1
