// Classic orientation fields built from a free-space mask and a target: the Dijkstra field
// (direction of the shortest 8-connected path to the target), the EDT-gradient field (parallel
// to the free-space edges, signed towards the target, pointing back in outside free space), and
// the shared post-steps (uniform filter, masking). All fields are forward, body frame, |v| <= 1.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "orfield/core/or_field.hpp"
#include "orfield/core/typed_grid.hpp"
#include "orfield/export.hpp"
#include "orfield/observe/grid_dijkstra.hpp"

namespace orfield::observe {

// The free cell nearest to `cell` (which may lie outside the grid); nullopt when none is free.
ORFIELD_API std::optional<core::CellIndex> nearestFreeCell(const core::Grid<std::uint8_t>& free,
                                                           core::CellIndex cell);

// Unit vectors back towards free space for every non-free cell (towards its nearest free cell);
// free cells are left untouched.
ORFIELD_API void fillBackInside(const core::Grid<std::uint8_t>& free, core::OrField* field);

// Di.: on reached free cells the unit step towards the targets; target cells repeat their
// neighbours' mean; unreached free cells are 0; outside free space back in when
// `outside_back_in`, else 0.
ORFIELD_API core::OrField dijkstraField(const core::Grid<std::uint8_t>& free,
                                        const std::vector<core::CellIndex>& targets,
                                        bool outside_back_in, DijkstraResult* dijkstra = nullptr);

struct GradientField {
  core::OrField field;
  // 1 where the field is well defined: outside free space with a non-zero gradient, or on a free
  // cell reached by the Dijkstra whose EDT gradient is not zero (ridges) and not a target.
  core::Grid<std::uint8_t> supervised;
  DijkstraResult dijkstra;
};

struct GradientFieldOptions {
  float ridge_epsilon = 1e-3f;  // |5x5 Sobel| below this (per unit EDT) is a ridge
  bool fill_ridges = true;      // ridges take the Dijkstra direction (else length 0)
  // maskDistance(free) when the caller already has it (it is not computed again); null: computed.
  const core::Grid<float>* free_distance = nullptr;
};

// Gr.: the perpendicular of the 5 x 5 Sobel gradient of the free-space EDT, flipped to agree
// with the Dijkstra direction towards `targets`; outside free space the gradient of the inverse
// EDT, negated so that it points back in.
ORFIELD_API GradientField gradientField(const core::Grid<std::uint8_t>& free,
                                        const std::vector<core::CellIndex>& targets,
                                        const GradientFieldOptions& options = {});

// The outside half of gradientField() alone (no Dijkstra, nothing computed inside): the same
// field and supervision on every non-free cell; free cells are 0 and unsupervised, and
// `dijkstra` is empty. The route-tangent training labels use it (observe/training_labels.hpp).
ORFIELD_API GradientField backInsideGradient(const core::Grid<std::uint8_t>& free,
                                             float ridge_epsilon = 1e-3f);

// The planners' uniform filter: mean over a size x size window (edge cells average the part
// inside the grid), not renormalised. size must be odd; 1 leaves the field as it is.
ORFIELD_API void uniformFilter(core::OrField* field, int size);

// Length 0 wherever mask == 0.
ORFIELD_API void maskField(core::OrField* field, const core::Grid<std::uint8_t>& mask);

}  // namespace orfield::observe
