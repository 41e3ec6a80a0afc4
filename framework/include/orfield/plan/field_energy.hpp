// Field energy of a path (paper §III-C, method-reference §5.1). Per cell crossed,
//   e = 1 - m (1 - theta / pi),  theta = angle between path direction and field, m = |field|,
// i.e. the area of the circular sector between the two unit vectors (theta / 2) over the
// half-disc area (pi / 2), blended with 1 ("no opinion") by the field's confidence m. Unitless.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <limits>

#include "orfield/core/or_field.hpp"
#include "orfield/core/path.hpp"
#include "orfield/core/status.hpp"
#include "orfield/core/typed_grid.hpp"
#include "orfield/export.hpp"
#include "orfield/plan/grid_traversal.hpp"

namespace orfield::plan {

// acos on [-1, 1] (argument clamped, so never NaN), absolute error < 1e-7 rad
// (Abramowitz & Stegun 4.4.46); several times faster than std::acos.
inline double clampedAcos(double x) {
  x = x < -1.0 ? -1.0 : (x > 1.0 ? 1.0 : x);
  const double a = std::abs(x);
  double p = -0.0012624911;
  p = p * a + 0.0066700901;
  p = p * a - 0.0170881256;
  p = p * a + 0.0308918810;
  p = p * a - 0.0501743046;
  p = p * a + 0.0889789874;
  p = p * a - 0.2145988016;
  p = p * a + 1.5707963050;
  const double r = std::sqrt(1.0 - a) * p;
  return x >= 0.0 ? r : M_PI - r;
}

// Energy of one cell whose field vector is `field` for a path of unit direction `unit_dir`
// (both in the body frame). A zero field gives 1; the result lies in [0, 1].
inline double cellEnergy(const Eigen::Vector2f& field, const Eigen::Vector2d& unit_dir) {
  const double fx = field.x(), fy = field.y();
  const double m2 = fx * fx + fy * fy;
  if (!(m2 > 1e-12)) return 1.0;
  const double m = std::sqrt(m2);
  const double theta = clampedAcos((fx * unit_dir.x() + fy * unit_dir.y()) / m);
  const double mm = m > 1.0 ? 1.0 : m;
  return 1.0 - mm * (1.0 - theta / M_PI);
}

struct ORFIELD_API EnergyOptions {
  // Added per crossed cell that the free space marks as not drivable (0 = off, the paper).
  double obstacle_weight = 0.0;
  const core::Grid<std::uint8_t>* free_space = nullptr;  // same geometry as the field, or null

  core::Status validate() const;
};

// Sums cell energies along segments and polylines on one field. Conventions, chosen so that a
// path's energy is the sum of its edges' energies (what RRT* accumulates):
// * the cell holding the path's first point is not counted (every path from the ego shares it);
// * a cell where two segments meet is counted once, with the incoming segment's direction;
// * cells outside the grid count 1 (no opinion); zero-length segments count nothing.
class ORFIELD_API FieldEnergy {
 public:
  explicit FieldEnergy(const core::OrField& field, EnergyOptions options = {})
      : field_(&field), geometry_(field.geometry()), options_(options) {
    use_obstacles_ = options_.obstacle_weight > 0.0 && options_.free_space != nullptr &&
                     options_.free_space->geometry().rows == geometry_.rows &&
                     options_.free_space->geometry().cols == geometry_.cols;
  }

  const core::GridGeometry& geometry() const { return geometry_; }

  // Energy of the cells crossed by a_m -> b_m after the one holding a_m. Once the running sum
  // exceeds `bound` it stops and returns that partial sum (> bound): callers that only want to
  // know whether the segment beats a bound save the rest of the walk.
  double segment(const Eigen::Vector2d& a_m, const Eigen::Vector2d& b_m,
                 double bound = std::numeric_limits<double>::infinity()) const {
    const Eigen::Vector2d d = b_m - a_m;
    const double len = d.norm();
    if (!(len > 0.0)) return 0.0;
    const Eigen::Vector2d u = d / len;
    double sum = 0.0;
    bool first = true;
    traverseCells(geometry_, a_m, b_m, [&](core::CellIndex c) {
      if (first) {
        first = false;
        return true;
      }
      sum += cellAt(c, u);
      return sum <= bound;
    });
    return sum;
  }

  // Energy of a polyline (metres, body frame); early exit past `bound` as segment().
  double path(const core::Path& path,
              double bound = std::numeric_limits<double>::infinity()) const {
    double sum = 0.0;
    for (std::size_t i = 1; i < path.points.size() && sum <= bound; ++i) {
      sum += segment(path.points[i - 1], path.points[i], bound - sum);
    }
    return sum;
  }

  // Energy of one cell for a path of unit direction u (outside the grid: 1).
  double cellAt(core::CellIndex c, const Eigen::Vector2d& u) const {
    if (!geometry_.contains(c)) return 1.0;
    double e = cellEnergy(field_->at(c), u);
    if (use_obstacles_ && options_.free_space->at(c) == 0) e += options_.obstacle_weight;
    return e;
  }

 private:
  const core::OrField* field_;
  core::GridGeometry geometry_;
  EnergyOptions options_;
  bool use_obstacles_ = false;
};

// Checks that a field can be planned on: present, non-empty, valid geometry, finite vectors of
// length <= 1, and not zero everywhere. The error names the problem (and the cell).
ORFIELD_API core::Status validatePlanningField(const core::OrField* field);

}  // namespace orfield::plan
