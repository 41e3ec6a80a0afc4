// Field filters used before planning (method-reference §5): the size x size uniform (box) filter
// with "nearest" edges that the authors apply to each component of the predicted field, without
// renormalising, and the 2 x 2 block mean that halves the resolution (Field-RRT* downsampling).
#pragma once

#include <cstdint>

#include "orfield/core/expected.hpp"
#include "orfield/core/or_field.hpp"
#include "orfield/core/typed_grid.hpp"
#include "orfield/export.hpp"

namespace orfield::plan {

// Box mean over size x size cells (odd size >= 1), edges replicated. Lengths stay <= 1.
ORFIELD_API core::Expected<core::OrField> uniformFilter(const core::OrField& field, int size);

// The grid of 2 x 2 blocks: rows/2 x cols/2 cells of twice the side, same metric extent.
ORFIELD_API core::GridGeometry halvedGeometry(const core::GridGeometry& geometry);
// 2 x 2 block means on halvedGeometry().
ORFIELD_API core::OrField downsampleField2(const core::OrField& field);
// Block is drivable when more than half of its cells are.
ORFIELD_API core::Grid<std::uint8_t> downsampleFreeSpace2(const core::Grid<std::uint8_t>& free);

}  // namespace orfield::plan
