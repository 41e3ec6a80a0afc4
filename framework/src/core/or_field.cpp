#include "orfield/core/or_field.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace orfield::core {

OrField OrField::uniform(const GridGeometry& geometry, const Eigen::Vector2f& direction) {
  OrField field(geometry);
  Eigen::Vector2f v = direction;
  const float n = v.norm();
  if (n > 1.f) v /= n;
  field.vectors_.fill(v);
  return field;
}

Eigen::Vector2f OrField::sample(const Eigen::Vector2d& p_m) const {
  const GridGeometry& g = geometry();
  // Cell centres sit at (r + 0.5, c + 0.5): shift so that integer coordinates hit centres.
  const Eigen::Vector2d rc = g.toCellCoords(p_m) - Eigen::Vector2d(0.5, 0.5);
  const double r = std::clamp(rc.x(), 0.0, static_cast<double>(g.rows - 1));
  const double c = std::clamp(rc.y(), 0.0, static_cast<double>(g.cols - 1));
  const int r0 = static_cast<int>(std::floor(r)), c0 = static_cast<int>(std::floor(c));
  const int r1 = std::min(r0 + 1, g.rows - 1), c1 = std::min(c0 + 1, g.cols - 1);
  const float fr = static_cast<float>(r - r0), fc = static_cast<float>(c - c0);
  const Eigen::Vector2f top = (1.f - fc) * at({r0, c0}) + fc * at({r0, c1});
  const Eigen::Vector2f bottom = (1.f - fc) * at({r1, c0}) + fc * at({r1, c1});
  return (1.f - fr) * top + fr * bottom;
}

Status OrField::validate() const {
  if (empty()) return invalidArgument("orientation field is empty (0 cells)");
  // One pass over the contiguous vectors; the slow path below only names the bad cell.
  constexpr float kMax2 = (1.f + 1e-4f) * (1.f + 1e-4f);
  bool ok = true;
  for (const Eigen::Vector2f& v : vectors().values()) {
    const float n2 = v.squaredNorm();
    ok &= n2 <= kMax2;  // false for NaN and inf too
  }
  if (ok) return Status::ok();
  const GridGeometry& g = geometry();
  for (int r = 0; r < g.rows; ++r) {
    for (int c = 0; c < g.cols; ++c) {
      const Eigen::Vector2f& v = at({r, c});
      if (!std::isfinite(v.x()) || !std::isfinite(v.y())) {
        return invalidArgument("orientation field cell (" + std::to_string(r) + ", " +
                               std::to_string(c) + ") is not finite");
      }
      if (v.norm() > 1.f + 1e-4f) {
        return invalidArgument("orientation field cell (" + std::to_string(r) + ", " +
                               std::to_string(c) + ") has length " + std::to_string(v.norm()) +
                               " > 1");
      }
    }
  }
  return Status::ok();
}

}  // namespace orfield::core
