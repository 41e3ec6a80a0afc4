// The planning circle: the thin (8-connected) ring of grid cells at a metric radius around a
// centre, counter-clockwise from the +x axis (straight ahead), in metres of the body frame.
// Field planners end their candidate paths (Field-Bezier) or pseudo targets (Field-RRT*) there.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "orfield/core/grid.hpp"
#include "orfield/export.hpp"

namespace orfield::plan {

// Cells crossed by the circle of `radius_m` around `centre_m` (body frame), thinned to an
// 8-connected ring (about 5.66 * radius / resolution cells), counter-clockwise from +x. Cells
// outside the grid are dropped. Empty when radius_m <= 0.
ORFIELD_API std::vector<core::CellIndex> planningCircleCells(const core::GridGeometry& geometry,
                                                             const Eigen::Vector2d& centre_m,
                                                             double radius_m);

}  // namespace orfield::plan
