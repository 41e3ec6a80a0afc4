// SimConfig: one simulator configuration file (configs/sim/*.yaml): the town, the LiDAR, the ego
// motion, the OSM noise, the closed-loop car and its interventions, the ENU anchor (lat/lon in
// degrees), the frame count and the seed.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "orfield/core/expected.hpp"
#include "orfield/export.hpp"
#include "orfield/sim/ego.hpp"
#include "orfield/sim/intervention_monitor.hpp"
#include "orfield/sim/lidar.hpp"
#include "orfield/sim/osm_noise.hpp"
#include "orfield/sim/town.hpp"
#include "orfield/sim/vehicle.hpp"

namespace orfield::sim {

struct SimConfig {
  TownParams town;
  LidarParams lidar;
  EgoParams ego;
  OsmNoiseParams osm_noise;
  VehicleParams vehicle;             // the closed-loop car (sim driver, closed_loop: true)
  InterventionParams interventions;  // when the closed-loop safety driver steps in
  double anchor_lat_deg = 49.0114;   // Karlsruhe, like KITTI
  double anchor_lon_deg = 8.4165;
  int frames = 200;
  std::uint64_t seed = 1;
  std::string sequence = "00";
};

// Errors name the file, the key and the value (unknown keys included).
ORFIELD_API core::Expected<SimConfig> loadSimConfig(const std::filesystem::path& file);
ORFIELD_API core::Expected<SimConfig> simConfigFromYaml(const YAML::Node& root,
                                                        const std::string& origin);

}  // namespace orfield::sim
