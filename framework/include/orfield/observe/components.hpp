// Connected components of grid masks and label images (4- or 8-connectivity), the building
// block of free-space cleaning and frontier extraction.
#pragma once

#include <cstdint>
#include <vector>

#include "orfield/core/typed_grid.hpp"
#include "orfield/export.hpp"

namespace orfield::observe {

// Component id per cell (>= 1) for cells with mask != 0, 0 elsewhere; *sizes[id] = cell count
// (sizes[0] = 0).
ORFIELD_API core::Grid<std::int32_t> labelComponents(const core::Grid<std::uint8_t>& mask,
                                                     bool eight_connected, std::vector<int>* sizes);

// The cells connected to `seed` whose value equals the seed's (1 in the result, else 0);
// an out-of-grid seed gives an all-zero mask.
ORFIELD_API core::Grid<std::uint8_t> regionOfMask(const core::Grid<std::uint8_t>& mask,
                                                  core::CellIndex seed, bool eight_connected);
ORFIELD_API core::Grid<std::uint8_t> regionOfLabel(const core::Grid<std::uint16_t>& labels,
                                                   core::CellIndex seed, bool eight_connected);

// Removes (sets to 0) every 4-connected same-label region of fewer than min_cells cells.
ORFIELD_API void removeSmallLabelRegions(core::Grid<std::uint16_t>* labels, int min_cells);

}  // namespace orfield::observe
