// OSM noise: what a real map gets wrong about the roads. Applied to the town's noise-free road
// graph: a global offset (1-6 m) and rotation (<= 3 deg), per-vertex jitter, vertex decimation
// (coarse polylines), missing side branches, spurious ways and a per-way centreline shift, and
// optionally a smooth warp (a registration error that wanders along the route, as the real OSM
// routes of KITTI do; docs/sim-ordering.md). All seeded; distances [m], angles [deg].
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <vector>

#include "orfield/core/expected.hpp"
#include "orfield/core/path.hpp"
#include "orfield/export.hpp"
#include "orfield/geo/road_graph.hpp"
#include "orfield/sim/ego.hpp"

namespace orfield::sim {

struct OsmNoiseParams {
  double offset_min_m = 1.0;
  double offset_max_m = 6.0;
  double rotation_max_deg = 3.0;
  double jitter_m = 0.8;                    // per-vertex, 1-sigma
  double decimation_m = 15.0;               // shape points closer than this are dropped (0 = keep)
  double missing_branch_probability = 0.1;  // ways off the route dropped
  int spurious_ways = 3;
  double centreline_shift_m = 1.0;  // per-way lateral shift, uniform in +-this
  // Smooth warp: every node moves by a sum of `kWarpModes` random plane waves whose wavelengths
  // are uniform in [0.5, 1.5] x warp_wavelength_m; warp_m is the RMS per axis (0 = off, the
  // default, which leaves every other draw unchanged).
  double warp_m = 0.0;
  double warp_wavelength_m = 400.0;
  static constexpr int kWarpModes = 4;

  core::Status validate() const;
};

ORFIELD_API core::Expected<OsmNoiseParams> osmNoiseParamsFromYaml(const YAML::Node& node,
                                                                  const std::string& origin);

struct NoisyOsm {
  geo::RoadGraph graph;       // the noisy map
  core::Path route;           // the route along the noisy ways, map frame [m]
  double offset_m = 0.0;      // the drawn global offset
  double rotation_deg = 0.0;  // the drawn global rotation
};

// `truth` must be Town::toRoadGraph() of the town the route was planned in (ways = roads).
ORFIELD_API core::Expected<NoisyOsm> applyOsmNoise(const geo::RoadGraph& truth,
                                                   const std::vector<RouteLeg>& legs,
                                                   const OsmNoiseParams& params,
                                                   std::uint64_t seed);

// The route along the ways of `graph` (noise-free or noisy) for the legs.
ORFIELD_API core::Path routeAlongWays(const geo::RoadGraph& graph,
                                      const std::vector<RouteLeg>& legs);

}  // namespace orfield::sim
