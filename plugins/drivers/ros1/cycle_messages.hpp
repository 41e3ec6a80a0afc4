// What the ros1 driver publishes for a cycle, built from framework types (C++20 side): the path
// as (x, y, yaw) poses, the OrField as decimated arrows, the free space as an occupancy grid and
// the status as one JSON object. `to_out` maps the ego frame of the cycle's frame into the
// published frame (the frame's pose for map, identity for the lidar frame).
#pragma once

#include <string>
#include <vector>

#include "orfield/core/observation.hpp"
#include "orfield/core/or_field.hpp"
#include "orfield/core/path.hpp"
#include "orfield/plugin/driver.hpp"
#include "ros1_types.hpp"

namespace orfield::ros1 {

std::vector<Eigen::Vector3d> pathPoses(const core::Trajectory& path, const core::Pose2& to_out);

std::vector<Arrow> fieldArrows(const core::OrField& field, const core::Pose2& to_out, int stride,
                               double min_strength);

// 0 = free, 100 = not drivable; the origin is the grid's rear-right corner in the output frame.
GridMsg freeSpaceGrid(const core::Grid<std::uint8_t>& free, const core::Pose2& to_out);

struct StatusCounters {
  std::int64_t scans_received = 0;
  std::int64_t dropped_scans = 0;
  std::int64_t dropped_nonfinite = 0;
  std::int64_t rejected = 0;
  std::string last_driver_error;
  // The GPS + OSM route (osm_route_file), when it is the route source.
  bool gps_route = false;
  std::int64_t gps_fixes = 0;
  double gps_travel_m = 0.0;
  double route_residual_m = -1.0;  // median cross-track residual of the last registration; -1: none
  std::string route_registration_error;  // the last failed (re-)registration, "" when it worked
};

std::string statusJson(const plugin::CycleReport& report, const StatusCounters& counters);

}  // namespace orfield::ros1
