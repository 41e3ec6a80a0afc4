#include "orfield/core/grid.hpp"

#include <string>

namespace orfield::core {

Status GridGeometry::validate() const {
  if (!(resolution_m > 0.0) || !std::isfinite(resolution_m)) {
    return invalidArgument("grid resolution_m = " + std::to_string(resolution_m) +
                           " must be a finite value > 0");
  }
  if (rows <= 0 || cols <= 0 || rows > 20000 || cols > 20000) {
    return invalidArgument("grid size " + std::to_string(rows) + " x " + std::to_string(cols) +
                           " must be within 1..20000 cells per side");
  }
  if (!std::isfinite(front_m) || !std::isfinite(left_m)) {
    return invalidArgument("grid front_m / left_m must be finite");
  }
  return Status::ok();
}

}  // namespace orfield::core
