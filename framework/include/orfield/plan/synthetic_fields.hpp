// Hand-built orientation fields for tests, benchmarks and demos: a straight corridor and a road
// that turns left at a junction, with the paper's layout by default (400 x 400 cells of 0.16 m,
// ego at the centre). Vectors are unit length on the road and point back onto it outside.
#pragma once

#include "orfield/core/grid.hpp"
#include "orfield/core/or_field.hpp"
#include "orfield/core/typed_grid.hpp"
#include "orfield/export.hpp"

namespace orfield::plan {

struct RoadShape {
  double half_width_m = 3.5;  // road half width [m]
  double pull_m = 4.0;        // outside the road the field bends back onto it over this distance
};

// A straight road along +x through the ego.
ORFIELD_API core::OrField straightCorridorField(const core::GridGeometry& geometry,
                                                const RoadShape& shape = {});

// A road along +x that turns left (+y) at a junction `junction_m` ahead: an arc of radius
// `turn_radius_m` joins the incoming road to the outgoing one.
ORFIELD_API core::OrField leftTurnField(const core::GridGeometry& geometry, double junction_m = 8.0,
                                        double turn_radius_m = 4.0, const RoadShape& shape = {});

// Cells within the road's half width are drivable (1), others not (0), for the same layouts.
ORFIELD_API core::Grid<std::uint8_t> straightCorridorFreeSpace(const core::GridGeometry& geometry,
                                                               const RoadShape& shape = {});
ORFIELD_API core::Grid<std::uint8_t> leftTurnFreeSpace(const core::GridGeometry& geometry,
                                                       double junction_m = 8.0,
                                                       double turn_radius_m = 4.0,
                                                       const RoadShape& shape = {});

}  // namespace orfield::plan
