// Route error: how far a (registered or simulated) OSM route lies from the driven trajectory.
// Every pose is matched to the route (windowed projection with monotone progress and a heading
// gate); per frame we measure the signed lateral offset of the route from the vehicle [m, left
// positive], the heading error of the route's direction [deg, counter-clockwise positive], the
// distance of the local target (the route point `lookahead_m` ahead of the match along the
// route) from the driven future [m] and how much the lateral offset changes over `lookahead_m`
// of driving [m]. Poses farther than `gap_m` from the route are route gaps (the route does not
// follow the street driven). Map frame, metres; angles in degrees in the report.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "orfield/core/expected.hpp"
#include "orfield/core/path.hpp"
#include "orfield/core/pose.hpp"
#include "orfield/core/status.hpp"
#include "orfield/export.hpp"

namespace orfield::eval {

struct ORFIELD_API RouteErrorParams {
  double lookahead_m = 30.0;       // local target distance ahead along the route (the swath ~32 m)
  double gap_m = 10.0;             // a pose farther than this from the route is in a route gap
  double heading_gate_deg = 90.0;  // a route segment must point within this of the heading
  double search_back_m = 20.0;     // matching window behind the previous match (arc length)
  double search_ahead_m = 60.0;    // and ahead of it

  core::Status validate() const;
};

struct RouteErrorFrame {
  std::size_t frame = 0;
  double route_s_m = 0.0;        // arc length of the match along the route
  double distance_m = 0.0;       // pose to route (unsigned)
  double lateral_m = 0.0;        // signed: > 0 when the route lies left of the vehicle
  double heading_deg = 0.0;      // route direction minus vehicle heading, wrapped to (-180, 180]
  double target_offset_m = 0.0;  // local target to the driven future; NaN near the end
  double drift_m = 0.0;  // |lateral after lookahead_m of driving - lateral now|; NaN near the end
  bool gap = false;      // distance_m > gap_m
};

// Distribution of one quantity over frames (NaN values skipped); all zero when n == 0.
struct RouteErrorStats {
  std::size_t n = 0;
  double mean = 0.0, median = 0.0, p90 = 0.0, max = 0.0;
};

ORFIELD_API RouteErrorStats routeErrorStats(std::vector<double> values);

struct RouteErrorReport {
  std::vector<RouteErrorFrame> frames;
  double route_length_m = 0.0;
  double trajectory_length_m = 0.0;
  // Over the frames outside gaps:
  RouteErrorStats abs_lateral_m, signed_lateral_m, abs_heading_deg, target_offset_m, drift_m;
  std::size_t gap_frames = 0;
  std::size_t gap_runs = 0;    // contiguous runs of gap frames
  double longest_gap_m = 0.0;  // driven length of the longest run
  double gap_fraction = 0.0;   // gap_frames / frames
};

// Fails when poses or route are empty, the route has fewer than 2 points or params are invalid.
ORFIELD_API core::Expected<RouteErrorReport> measureRouteError(
    const std::vector<core::Pose2>& poses, const core::Path& route,
    const RouteErrorParams& params = {});

// A markdown table of the report (one row per quantity) and its JSON form (summary only, or
// with the per-frame rows).
ORFIELD_API std::string formatRouteErrorTable(const RouteErrorReport& report,
                                              const std::string& title);
ORFIELD_API std::string formatRouteErrorJson(const RouteErrorReport& report, bool per_frame);

}  // namespace orfield::eval
