// Ego motion in a Town: a route through the road graph from a start to a goal junction (with an
// optional U-turn at a dead end), driven in the right-hand lane with smoothed, curvature-limited
// turns and a speed profile (lateral and longitudinal acceleration limits), sampled at 10 Hz.
// Map frame ENU [m], yaw [rad], speeds [m/s].
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <vector>

#include "orfield/core/expected.hpp"
#include "orfield/core/path.hpp"
#include "orfield/core/pose.hpp"
#include "orfield/export.hpp"
#include "orfield/sim/town.hpp"

namespace orfield::sim {

struct EgoParams {
  double speed_max_mps = 9.0;
  double lateral_accel_mps2 = 2.0;
  double accel_mps2 = 1.2;
  double decel_mps2 = 2.0;
  double smoothing_m = 7.0;  // moving-average window that rounds the corners [m]
  bool u_turn = true;        // route through the town's dead end and back
  double rate_hz = 10.0;
  double odometry_drift_percent = 0.0;  // scale error of the written poses (0 = exact)
  double odometry_yaw_drift_deg_per_100m = 0.0;

  core::Status validate() const;
};

ORFIELD_API core::Expected<EgoParams> egoParamsFromYaml(const YAML::Node& node,
                                                        const std::string& origin);

struct RouteLeg {
  std::size_t road = 0;  // index into Town::roads (= way index of Town::toRoadGraph)
  bool forward = true;   // driven from -> to
};

struct EgoRoute {
  std::vector<RouteLeg> legs;
  core::Path centreline;           // the noise-free OSM route (road centrelines) [m]
  core::Path lane_path;            // the smoothed right-lane path driven [m]
  std::vector<core::Pose2> poses;  // exact vehicle poses at rate_hz
  std::vector<double> stamps_s;
  std::vector<double> speeds_mps;
  std::vector<core::Pose2> odometry;  // the poses with drift (== poses when drift is 0)
  bool has_u_turn = false;
};

ORFIELD_API core::Expected<EgoRoute> planEgoRoute(const Town& town, const EgoParams& params,
                                                  std::uint64_t seed);

// A closed tour of the town for the closed-loop test: from a junction with >= 3 roads, to the
// nearest road not yet driven and along it, until `coverage` of the roads are driven, then back
// to the start (dead ends are driven in and out). Start `start` of `starts` begins the same tour
// start/starts of its legs later. Driven in the right-hand lane like planEgoRoute.
ORFIELD_API core::Expected<EgoRoute> planTourRoute(const Town& town, const EgoParams& params,
                                                   std::uint64_t seed, int start = 0,
                                                   int starts = 1, double coverage = 0.9);

// The 3-D sensor pose of a vehicle pose: on the ground, tilted by the terrain, mounted higher.
ORFIELD_API core::Pose3 sensorPose(const Town& town, const core::Pose2& vehicle,
                                   double mount_height_m);

}  // namespace orfield::sim
