// Frame: what a driver delivers at one time step: a scan, its pose, its time and the route.
// Ground truth (the future trajectory, the full observation) is optional and may be read only by
// oracle field sources and by the evaluator. A closed-loop driver also reports what its vehicle
// did since the previous frame (DriveReport), for the closed-loop evaluation only.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "orfield/core/path.hpp"
#include "orfield/core/point_cloud.hpp"
#include "orfield/core/pose.hpp"

namespace orfield::core {

struct GroundTruth {
  Path future_ego;              // the driven future, in the ego frame at this time step [m]
  PointCloud full_observation;  // past and future scans aggregated into this frame (oracles only)
};

// A manual intervention in a closed-loop drive: the vehicle failed and was put back on the
// reference trajectory, as a safety driver would.
struct Intervention {
  double stamp_s = 0.0;        // simulated time of the failure [s]
  Eigen::Vector2d position_m;  // where the vehicle failed, map frame [m]
  std::string cause;           // off_road | collision | off_route | no_progress
  std::string detail;          // e.g. "5.3 m from the reference"
};

// Closed loop only: what the vehicle did between the previous frame and this one (map frame).
struct DriveReport {
  std::vector<Pose2> driven;                // vehicle poses of the integration steps
  std::vector<Intervention> interventions;  // since the previous frame
  std::shared_ptr<const Path> reference;    // the whole reference trajectory (a manual drive)
  double progress_m = 0.0;                  // along the reference
  double cross_track_m = 0.0;               // distance to the lane centre now [m]
  bool finished = false;                    // the reference is driven to its end
};

struct Frame {
  std::string sequence;               // e.g. "08"
  std::int64_t index = 0;             // frame number inside the sequence
  double stamp_s = 0.0;               // time [s]
  Pose3 pose = Pose3::Identity();     // sensor pose in the map frame
  PointCloud cloud;                   // the scan, sensor frame (may be empty: route-only replay)
  std::shared_ptr<const Path> route;  // the whole OSM route in the map frame
  std::optional<GroundTruth> ground_truth;
  std::optional<DriveReport> drive;  // closed-loop drivers only
};

}  // namespace orfield::core
