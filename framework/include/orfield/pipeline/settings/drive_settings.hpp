// DriveSettings: the experiment's `drive:` section, read by `orfield drive` (the closed-loop
// online test): the scenes (an id and a sim config each; paths relative to the experiment's
// folder), the starting positions per scene, the time limit per drive, the planning-cycle budget
// and how measured compute time advances the simulated clock (realtime_factor). Unknown keys and
// bad values are errors naming the key.
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>
#include <vector>

#include "orfield/core/expected.hpp"
#include "orfield/export.hpp"

namespace orfield::pipeline {

struct DriveScene {
  std::string id;                    // e.g. "small"
  std::filesystem::path sim_config;  // absolute
};

struct ORFIELD_API DriveSettings {
  std::vector<DriveScene> scenes;
  int starts = 3;                  // starting positions per scene, evenly along its tour
  double time_limit_s = 600.0;     // simulated seconds per drive
  double cycle_budget_ms = 100.0;  // a cycle longer than this is late (the scan rate is 10 Hz)
  // Simulated compute time = measured x factor: 1 = real time on this machine, 0 = compute time
  // not counted (every cycle takes one scan period), other values study slower or faster CPUs.
  double realtime_factor = 1.0;
  double tour_coverage = 0.9;  // share of a town's roads its tour drives

  core::Status validate() const;
  // Keys: scenes [{id, sim}], starts, time_limit_s, cycle_budget_ms, realtime_factor,
  // tour_coverage. `sim` paths are resolved against `base_dir`.
  static core::Expected<DriveSettings> fromYaml(const YAML::Node& node,
                                                const std::filesystem::path& base_dir);
};

}  // namespace orfield::pipeline
