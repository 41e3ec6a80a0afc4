// Observation: everything a field source or planner may use at time t, built once per frame by
// the framework's observation pipeline and shared read-only by every plugin of an ablation.
// Optional members are filled only when the experiment's observation settings ask for them.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>

#include "orfield/core/frame.hpp"
#include "orfield/core/grid.hpp"
#include "orfield/core/or_field.hpp"
#include "orfield/core/path.hpp"
#include "orfield/core/typed_grid.hpp"

namespace orfield::core {

struct Observation {
  GridGeometry geometry;                         // the BEV grid, ego-centred body frame
  Pose2 ego_in_map;                              // planar ego pose in the map frame
  Grid<std::array<float, 3>> bev;                // mean intensity, max height, density (each 0..1)
  std::optional<Grid<std::uint8_t>> free_space;  // 1 = drivable, when a free-space source is set
  Path route_window;                             // local OSM route in the ego frame [m]
  Path curve;                                    // its smooth curve (Bezier) [m]
  std::optional<OrField> initial_field;          // tangent of the nearest curve point
  std::optional<Grid<float>> distance_map;       // distance to the curve, normalised to [0, 1]
  std::shared_ptr<const Frame> frame;            // the source frame (ground truth: oracles only)
  // Oracle free space from the full (past + future) observation, when the frame has one.
  std::optional<Grid<std::uint8_t>> full_free_space;
  std::optional<Grid<std::uint16_t>> labels;  // semantic class per cell, when the scan has labels
  std::size_t route_matched = 0;              // index in route_window of the matched route point
};

}  // namespace orfield::core
