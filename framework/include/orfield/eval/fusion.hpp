// Trajectory-level fusion (paper, Metrics, Fig. metricpie (b)): the plans of the last K time
// steps are fused into one waypoint per step, and the waypoints of all steps form the planned
// trajectory over the scene. Positions in metres, variances in square metres.
//
// For step t with ego pose x_t (map frame) and each step s = t-K+1..t whose plan is usable
// (>= 2 finite points, length > 0):
//   * plan s (ego frame of step s, starting at the ego) is mapped into the map frame by x_s;
//   * d_st = sum_{i=s}^{t-1} |x_{i+1} - x_i|, the distance driven from step s to step t;
//   * the candidate p_s is the point of plan s at arc length d_st + lookahead_m from its first
//     point (a shorter plan is extended straight along its last non-degenerate segment), i.e.
//     the same distance ahead of x_t for every s;
//   * its variance is sigma_s^2 = prior_variance_m2 + variance_growth_m2_per_m * (d_st +
//     lookahead_m): predictions further ahead of their own ego are less certain.
// The fused waypoint is the inverse-variance weighted mean
//   p_hat_t = sum_s p_s / sigma_s^2 / sum_s 1 / sigma_s^2.
// A step with no candidate (no usable plan in its window, or a non-finite ego pose) gives no
// waypoint and is counted in `skipped`.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <vector>

#include "orfield/core/expected.hpp"
#include "orfield/core/path.hpp"
#include "orfield/core/pose.hpp"
#include "orfield/core/status.hpp"
#include "orfield/export.hpp"

namespace orfield::eval {

struct ORFIELD_API FusionParams {
  double lookahead_m = 10.0;               // distance of the waypoint ahead of x_t [m], > 0
  int window_steps = 3;                    // K: steps fused, the current one included, [1, 1000]
  double prior_variance_m2 = 0.25;         // variance of a prediction 0 m ahead [m^2], > 0
  double variance_growth_m2_per_m = 0.05;  // added variance per metre ahead [m^2/m], >= 0

  core::Status validate() const;
  // Reads a YAML map with the keys above (missing keys keep their defaults; a null node gives
  // the defaults); an unknown key or a value of the wrong type is an error naming the key. The
  // result is validated.
  static core::Expected<FusionParams> fromYaml(const YAML::Node& node);
  // The four keys with their values here (fromYaml(toYaml()) gives these parameters).
  YAML::Node toYaml() const;
};

// One time step: the ego pose in the map frame and the plan made there, in that step's ego frame
// [m], starting at the ego. The plan may be empty (the planner failed).
struct PlanStep {
  std::int64_t frame = 0;
  core::Pose2 ego_in_map;
  core::Path plan_ego;
};

// The fused waypoints in the map frame [m], one per step that had a candidate, with that step's
// frame number; `skipped` counts the steps that gave none.
struct FusedTrajectory {
  core::Path waypoints_map;
  std::vector<std::int64_t> frames;
  int skipped = 0;
};

// Fuses `steps` (in time order) as described above. Parameters that fail validate() give no
// waypoints, every step counted as skipped.
ORFIELD_API FusedTrajectory fuseTrajectory(const std::vector<PlanStep>& steps,
                                           const FusionParams& params);

}  // namespace orfield::eval
