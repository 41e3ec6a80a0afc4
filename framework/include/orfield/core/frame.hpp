// Frame: what a driver delivers at one time step: a scan, its pose, its time and the route.
// Ground truth (the future trajectory, the full observation) is optional and may be read only by
// oracle field sources and by the evaluator.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "orfield/core/path.hpp"
#include "orfield/core/point_cloud.hpp"
#include "orfield/core/pose.hpp"

namespace orfield::core {

struct GroundTruth {
  Path future_ego;              // the driven future, in the ego frame at this time step [m]
  PointCloud full_observation;  // past and future scans aggregated into this frame (oracles only)
};

struct Frame {
  std::string sequence;               // e.g. "08"
  std::int64_t index = 0;             // frame number inside the sequence
  double stamp_s = 0.0;               // time [s]
  Pose3 pose = Pose3::Identity();     // sensor pose in the map frame
  PointCloud cloud;                   // the scan, sensor frame (may be empty: route-only replay)
  std::shared_ptr<const Path> route;  // the whole OSM route in the map frame
  std::optional<GroundTruth> ground_truth;
};

}  // namespace orfield::core
