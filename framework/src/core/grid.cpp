#include "orfield/core/grid.hpp"

#include <cstdio>
#include <string>

namespace orfield::core {
namespace {

// Limits that follow from the method: a planning grid of at most 4096 x 4096 cells (an
// observation holds about a dozen grids, so 16.8 M cells is already gigabytes) and cells of at
// least 1 cm (finer than any LiDAR's accuracy).
constexpr std::size_t kMaxCells = std::size_t{4096} * 4096;
constexpr double kMinResolutionM = 0.01;

}  // namespace

Status GridGeometry::validate() const {
  if (!(resolution_m >= kMinResolutionM) || !std::isfinite(resolution_m)) {
    char value[32];
    std::snprintf(value, sizeof value, "%g", resolution_m);
    return invalidArgument(std::string("grid resolution_m = ") + value +
                           " must be a finite value >= 0.01 m (1 cm cells)");
  }
  if (rows <= 0 || cols <= 0 || rows > 20000 || cols > 20000) {
    return invalidArgument("grid size " + std::to_string(rows) + " x " + std::to_string(cols) +
                           " must be within 1..20000 cells per side");
  }
  if (cellCount() > kMaxCells) {
    return invalidArgument("grid size " + std::to_string(rows) + " x " + std::to_string(cols) +
                           " = " + std::to_string(cellCount()) + " cells is more than " +
                           std::to_string(kMaxCells) +
                           " (4096 x 4096): coarsen resolution_m or shrink rows/cols");
  }
  if (!std::isfinite(front_m) || !std::isfinite(left_m)) {
    return invalidArgument("grid front_m / left_m must be finite");
  }
  return Status::ok();
}

}  // namespace orfield::core
