// Exact grid traversal (Amanatides & Woo): every cell a straight segment truly crosses, in order,
// in the grid's continuous cell coordinates (core/grid.hpp). Consecutive cells share an edge; a
// segment passing exactly through a cell corner visits the column neighbour first.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "orfield/core/grid.hpp"

namespace orfield::plan {

// Calls visit(core::CellIndex) for each cell crossed by the segment a_rc -> b_rc (continuous
// cell coordinates (row, col); cells outside the grid are visited too: check contains()).
// visit returns false to stop early. Returns the number of cells visited.
template <class Visit>
int traverseCellCoords(const Eigen::Vector2d& a_rc, const Eigen::Vector2d& b_rc, Visit&& visit) {
  int r = static_cast<int>(std::floor(a_rc.x()));
  int c = static_cast<int>(std::floor(a_rc.y()));
  const int r_end = static_cast<int>(std::floor(b_rc.x()));
  const int c_end = static_cast<int>(std::floor(b_rc.y()));
  const int n = std::abs(r_end - r) + std::abs(c_end - c) + 1;
  const double dr = b_rc.x() - a_rc.x(), dc = b_rc.y() - a_rc.y();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const int step_r = dr > 0 ? 1 : -1, step_c = dc > 0 ? 1 : -1;
  // Parameter t (0 at a, 1 at b) of the next row / column boundary, and its increment per cell.
  const double dt_r = dr != 0.0 ? std::abs(1.0 / dr) : kInf;
  const double dt_c = dc != 0.0 ? std::abs(1.0 / dc) : kInf;
  double t_r = dr > 0 ? (r + 1 - a_rc.x()) * dt_r : (dr < 0 ? (a_rc.x() - r) * dt_r : kInf);
  double t_c = dc > 0 ? (c + 1 - a_rc.y()) * dt_c : (dc < 0 ? (a_rc.y() - c) * dt_c : kInf);
  for (int i = 0; i < n; ++i) {
    if (!visit(core::CellIndex{r, c})) return i + 1;
    if (i + 1 == n) break;
    // Never step past the end cell along an axis: guards against rounding at the last boundary.
    const bool row_done = r == r_end, col_done = c == c_end;
    if (col_done || (!row_done && t_r < t_c)) {
      r += step_r;
      t_r += dt_r;
    } else {
      c += step_c;
      t_c += dt_c;
    }
  }
  return n;
}

// The same for a segment in metres (body frame) on `geometry`.
template <class Visit>
int traverseCells(const core::GridGeometry& geometry, const Eigen::Vector2d& a_m,
                  const Eigen::Vector2d& b_m, Visit&& visit) {
  return traverseCellCoords(geometry.toCellCoords(a_m), geometry.toCellCoords(b_m),
                            static_cast<Visit&&>(visit));
}

}  // namespace orfield::plan
