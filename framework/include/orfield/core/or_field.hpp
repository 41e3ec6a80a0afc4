// OrField: the orientation field. One 2-vector per cell in the body frame (x forward, y left)
// that points the way to drive (forward-pointing, never stored backwards); its length in [0, 1]
// is the field's strength or confidence, 0 meaning "no opinion".
#pragma once

#include <Eigen/Core>

#include "orfield/core/status.hpp"
#include "orfield/core/typed_grid.hpp"
#include "orfield/export.hpp"

namespace orfield::core {

class ORFIELD_API OrField {
 public:
  OrField() = default;
  explicit OrField(const GridGeometry& geometry) : vectors_(geometry, Eigen::Vector2f::Zero()) {}

  // Every cell holds `direction` (scaled to length <= 1).
  static OrField uniform(const GridGeometry& geometry, const Eigen::Vector2f& direction);

  const GridGeometry& geometry() const { return vectors_.geometry(); }
  bool empty() const { return vectors_.empty(); }

  const Eigen::Vector2f& at(CellIndex c) const { return vectors_.at(c); }
  Eigen::Vector2f& at(CellIndex c) { return vectors_.at(c); }
  float strength(CellIndex c) const { return vectors_.at(c).norm(); }

  // Bilinear sample at a metric point; points outside the grid take the nearest edge value.
  Eigen::Vector2f sample(const Eigen::Vector2d& p_m) const;

  // Every vector finite and of length <= 1 (+1e-4); names the first offending cell.
  Status validate() const;

  Grid<Eigen::Vector2f>& vectors() { return vectors_; }
  const Grid<Eigen::Vector2f>& vectors() const { return vectors_; }

 private:
  Grid<Eigen::Vector2f> vectors_;
};

}  // namespace orfield::core
