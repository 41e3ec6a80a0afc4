// Procedural town: a seeded road graph (grid with jitter, curved edges, T/X/Y junctions, dead
// ends, roundabouts) with lanes, parking lanes, sidewalks behind curbs, buildings, trees, poles,
// fences and parked cars, as a labelled triangle mesh in the local ENU map frame [m]. Labels are
// SemanticKITTI ids (road 40, parking 44, sidewalk 48, building 50, fence 51, vegetation 70, trunk
// 71, terrain 72, pole 80, car 10).
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "orfield/core/expected.hpp"
#include "orfield/core/path.hpp"
#include "orfield/export.hpp"
#include "orfield/geo/road_graph.hpp"

namespace orfield::sim {

namespace label {
constexpr std::uint16_t kCar = 10, kRoad = 40, kParking = 44, kSidewalk = 48, kBuilding = 50,
                        kFence = 51, kVegetation = 70, kTrunk = 71, kTerrain = 72, kPole = 80;
}  // namespace label

struct TownParams {
  std::string style = "european";  // european | suburban (documentation; values below rule)
  double size_m = 300.0;           // square town side [m]
  double block_m = 70.0;           // mean junction spacing [m]
  double junction_jitter_m = 8.0;  // random shift of junctions [m]
  double lane_width_m = 3.2;
  int lanes_min = 1;  // lanes per direction
  int lanes_max = 2;
  double oneway_probability = 0.15;
  double parking_probability = 0.5;  // per road side
  double parking_width_m = 2.2;
  double sidewalk_width_m = 2.5;
  double curb_height_m = 0.15;          // 0.10-0.20
  double edge_drop_probability = 0.15;  // grid edges removed (T junctions, dead ends)
  double diagonal_probability = 0.1;    // extra diagonal edges (Y junctions)
  double curve_probability = 0.3;       // edges bent into a curve
  double curve_bulge_m = 12.0;
  int roundabouts = 0;                // inner X/T junctions replaced by a one-way ring (CCW)
  double roundabout_radius_m = 14.0;  // ring centreline radius [m], <= block_m / 3
  double setback_min_m = 0.5;
  double setback_max_m = 2.0;
  double building_gap_probability = 0.15;  // gap (driveway) after a building
  double building_height_min_m = 9.0;
  double building_height_max_m = 22.0;
  double building_depth_m = 14.0;
  double tree_spacing_m = 15.0;  // along sidewalks, 0 = no trees
  double pole_spacing_m = 30.0;
  double fence_probability = 0.2;  // fences along gaps/front yards
  double parked_car_probability = 0.6;
  double slope_percent = 2.0;   // gentle terrain slope
  double grass_fraction = 0.3;  // terrain cells that are grass (different reflectance)
  double ground_cell_m = 0.5;   // ground mesh resolution

  core::Status validate() const;
};

// Reads the `town:` map of a sim config; unknown keys and out-of-range values are errors naming
// `origin` and the key.
ORFIELD_API core::Expected<TownParams> townParamsFromYaml(const YAML::Node& node,
                                                          const std::string& origin);

struct TownRoad {
  std::size_t from = 0, to = 0;                      // junction indices
  core::Path centreline;                             // from -> to, sampled every ~2 m [m]
  int lanes_forward = 1;                             // lanes in the from -> to direction
  int lanes_backward = 1;                            // 0 = one-way
  bool parking_left = false, parking_right = false;  // relative to from -> to
  double halfWidth(double lane_w) const { return 0.5 * lane_w * (lanes_forward + lanes_backward); }
};

struct TownMesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3i> triangles;
  std::vector<std::uint16_t> labels;  // one per triangle
  std::vector<float> reflectance;     // one per triangle, in [0, 1]

  void addBox(const Eigen::Vector3f& centre, const Eigen::Vector3f& half, float yaw,
              std::uint16_t label, float refl, bool bottom = false);
};

struct ORFIELD_API Town {
  TownParams params;
  std::vector<Eigen::Vector2d> junctions;
  std::vector<TownRoad> roads;
  TownMesh mesh;
  // Ground raster (row-major, cell (r, c) centre at origin + (c + .5, r + .5) * cell).
  int raster_w = 0, raster_h = 0;
  Eigen::Vector2d raster_origin = Eigen::Vector2d::Zero();
  std::vector<std::uint16_t> ground_label;
  std::vector<std::uint8_t> occupied;  // buildings, fences, trees, cars

  double groundZ(double x, double y) const;  // terrain height without curbs [m]
  std::uint16_t groundLabelAt(double x, double y) const;
  bool drivable(double x, double y) const;    // road or parking
  bool occupiedAt(double x, double y) const;  // a building, fence, tree (false outside)
  // Junction-to-junction road graph as OSM-like ways (noise-free), anchored at lat/lon.
  geo::RoadGraph toRoadGraph(double anchor_lat, double anchor_lon) const;
};

ORFIELD_API core::Expected<Town> buildTown(const TownParams& params, std::uint64_t seed);

}  // namespace orfield::sim
