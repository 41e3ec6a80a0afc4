// Exact Euclidean distance transforms on a grid (Felzenszwalb-Huttenlocher, two 1-D passes),
// in cells. Seeds may lie outside the grid (a route curve that leaves the BEV window); every
// result cell gets the distance to, and the index of, its nearest seed.
#pragma once

#include <cstdint>
#include <vector>

#include "orfield/core/grid.hpp"
#include "orfield/core/typed_grid.hpp"
#include "orfield/export.hpp"

namespace orfield::observe {

struct NearestSeed {
  core::Grid<float> distance;        // Euclidean distance to the nearest seed [cells]; +inf if none
  core::Grid<std::int32_t> nearest;  // index into the seed list; -1 if there is no seed
};

// Nearest of `seeds` (cell indices, possibly outside the grid) for every cell of `geometry`.
// Seeds farther than one grid size outside are clamped to that margin (their distances are then
// lower bounds, irrelevant at that range).
ORFIELD_API NearestSeed nearestSeedTransform(const core::GridGeometry& geometry,
                                             const std::vector<core::CellIndex>& seeds);

// EDT of a mask: for every cell with mask != 0, the distance [cells] to the nearest cell with
// mask == 0 (0 on those cells). Where the whole grid is non-zero, distances are +inf. When
// `nearest` is given, it receives the linear index of that nearest zero cell (-1: none).
ORFIELD_API core::Grid<float> maskDistance(const core::Grid<std::uint8_t>& mask,
                                           core::Grid<std::int32_t>* nearest = nullptr);

// 5 x 5 Sobel derivative of a scalar grid, (d/d_row, d/d_col) per cell, replicate border.
ORFIELD_API core::Grid<Eigen::Vector2f> sobel5(const core::Grid<float>& values);

}  // namespace orfield::observe
