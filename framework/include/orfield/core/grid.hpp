// GridGeometry: the ONE metric<->cell convention of orfield. Metric coordinates are in the ego
// body frame (REP-103: x forward, y left, metres). Row 0 is the far front edge and rows grow
// backwards (-x); col 0 is the left edge and cols grow to the right (-y). An image of a grid
// therefore shows forward up and left on the left. Cell (r, c) covers
//   x in (front_m - (r+1)*res, front_m - r*res],  y in (left_m - (c+1)*res, left_m - c*res].
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstddef>

#include "orfield/core/status.hpp"
#include "orfield/export.hpp"

namespace orfield::core {

struct CellIndex {
  int row = 0;
  int col = 0;
  friend bool operator==(const CellIndex&, const CellIndex&) = default;
};

struct ORFIELD_API GridGeometry {
  double resolution_m = 0.16;  // cell side [m]
  int rows = 400;              // cells along x (forward)
  int cols = 400;              // cells along y (left)
  double front_m = 32.0;       // distance from the ego to the front edge [m]
  double left_m = 32.0;        // distance from the ego to the left edge [m]

  // A grid of rows x cols cells with the ego at its centre (the paper's layout).
  static GridGeometry centred(double resolution_m, int rows, int cols) {
    return {resolution_m, rows, cols, 0.5 * rows * resolution_m, 0.5 * cols * resolution_m};
  }

  // Names the offending parameter and value when the geometry is unusable.
  Status validate() const;

  std::size_t cellCount() const { return static_cast<std::size_t>(rows) * cols; }
  bool contains(CellIndex c) const {
    return c.row >= 0 && c.row < rows && c.col >= 0 && c.col < cols;
  }
  std::size_t linearIndex(CellIndex c) const {
    return static_cast<std::size_t>(c.row) * cols + c.col;
  }

  // Continuous cell coordinates (row, col); the centre of cell (r, c) is (r + 0.5, c + 0.5).
  Eigen::Vector2d toCellCoords(const Eigen::Vector2d& p_m) const {
    return {(front_m - p_m.x()) / resolution_m, (left_m - p_m.y()) / resolution_m};
  }
  Eigen::Vector2d fromCellCoords(const Eigen::Vector2d& rc) const {
    return {front_m - rc.x() * resolution_m, left_m - rc.y() * resolution_m};
  }

  // The cell that contains a metric point (it may lie outside the grid: check contains()).
  CellIndex cellOf(const Eigen::Vector2d& p_m) const {
    const Eigen::Vector2d rc = toCellCoords(p_m);
    return {static_cast<int>(std::floor(rc.x())), static_cast<int>(std::floor(rc.y()))};
  }
  Eigen::Vector2d centreOf(CellIndex c) const { return fromCellCoords({c.row + 0.5, c.col + 0.5}); }
  CellIndex egoCell() const { return cellOf(Eigen::Vector2d::Zero()); }

  // A direction (dx, dy) in the body frame as a (d_row, d_col) step, and back.
  static Eigen::Vector2d toCellDirection(const Eigen::Vector2d& d) { return -d; }
  static Eigen::Vector2d fromCellDirection(const Eigen::Vector2d& drc) { return -drc; }

  friend bool operator==(const GridGeometry&, const GridGeometry&) = default;
};

}  // namespace orfield::core
