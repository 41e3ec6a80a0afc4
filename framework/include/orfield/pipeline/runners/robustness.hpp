// Robustness analysis (the paper's rotated-route experiment): at one frame, the whole OSM route
// is rotated about the ego from 0 to 360 deg; every (field, planner) pair of the experiment's
// ablation plans on each rotated route, and we report per method the share of planned points
// (every 0.5 m of arc length) that lie in the observation's free space. Writes robustness.csv,
// robustness.md and the pictures robustness.png / robustness_<method>.png into a folder.
#pragma once

#include <spdlog/logger.h>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "orfield/config/experiment.hpp"
#include "orfield/core/expected.hpp"
#include "orfield/core/path.hpp"
#include "orfield/core/pose.hpp"
#include "orfield/core/typed_grid.hpp"
#include "orfield/export.hpp"
#include "orfield/plugin/plugin_host.hpp"

namespace orfield::pipeline {

struct RobustnessOptions {
  std::int64_t frame = 0;         // the driver's frame index to analyse
  double step_deg = 6.0;          // rotation step, in (0, 180]
  std::filesystem::path out_dir;  // created when missing
  std::vector<std::string> only;  // as `orfield ablate --only` (all pairs when empty)
};

struct RobustnessMethodResult {
  std::string method;  // Experiment::methodName(field, planner)
  std::string field, planner;
  double inside_share = 0.0;  // mean over the angles that gave a path (0 when none did)
  double pooled_share = 0.0;  // all inside points / all points over those angles
  int plans = 0;              // angles with a path
  int failed = 0;             // angles whose field or planner failed or gave no path
};

// `route_map` rotated by `angle_rad` about `centre` (map frame): p' = c + R(a) (p - c).
ORFIELD_API core::Path rotateRouteAbout(const core::Path& route_map, const Eigen::Vector2d& centre,
                                        double angle_rad);

// The points of `path` (ego frame), resampled every `step_m` of arc length, and how many of them
// fall on a free cell (!= 0) of `free_space`; points outside the grid count as outside.
struct InsideCount {
  int points = 0;
  int inside = 0;
};
ORFIELD_API InsideCount countInsideFreeSpace(const core::Path& path,
                                             const core::Grid<std::uint8_t>& free_space,
                                             double step_m = 0.5);

// Runs the analysis at options.frame. Errors: step_deg outside (0, 180] (names --step-deg), a
// frame past the end of the sequence (names the frame and the last index), an observation
// without free space (names observation.free_space), an unknown --only name.
ORFIELD_API core::Expected<std::vector<RobustnessMethodResult>> runRobustness(
    const config::Experiment& experiment, plugin::PluginHost& host,
    const RobustnessOptions& options, const std::shared_ptr<spdlog::logger>& logger);

}  // namespace orfield::pipeline
