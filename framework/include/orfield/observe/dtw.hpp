// Memory-bounded DTW between a trajectory and a route (both map frame [m]): the alignment behind
// dtwAlign (route_window.hpp). The cumulative cost is kept one row at a time; the back-trace
// needs the step taken into every cell (2 bits a cell), which for poses x route points cells
// would be quadratic memory (a 1 M-point route against 4000 poses: 1 GB). Here the step bits are
// kept for at most `step_budget_bytes` at once: a problem over the budget is split at its middle
// trajectory row (Hirschberg-style divide and conquer: the cost row before the split is
// recomputed and kept, the upper half is traced first, its exit column ends the lower half).
// The forward costs are recomputed with the same operations, so the path and the result are
// exactly those of the quadratic form, ties included. Memory: step_budget_bytes plus one cost row
// (8 bytes a route point) per halving, log2(poses / rows that fit the budget) of them; time: up
// to about (1 + halvings / 2) times the quadratic form's, and the same when the budget suffices.
#pragma once

#include <cstddef>
#include <vector>

#include "orfield/core/path.hpp"
#include "orfield/export.hpp"

namespace orfield::observe {

// Step bits kept at once by dtwAlign: 64 MiB (256 M cells; a 10 000-point route against 25 000
// poses fits without splitting).
inline constexpr std::size_t kDtwStepBudgetBytes = std::size_t{64} << 20;

// dtwAlign with an explicit budget for the step bits (at least one trajectory row is always
// kept, whatever the budget). For every trajectory index, the geometrically closest of its
// matched route indices; empty when either input is empty.
ORFIELD_API std::vector<std::size_t> dtwAlignWithin(const core::Path& trajectory,
                                                    const core::Path& route,
                                                    std::size_t step_budget_bytes);

}  // namespace orfield::observe
