// The initial orientation field and the distance map: every cell takes the tangent of its
// nearest curve sample (unit length, forward), and the distance d [cells] to it becomes
// 1 - d / (min(rows, cols) / 2), clipped to [0, 1] by default (the paper leaves it unclipped).
#pragma once

#include <vector>

#include "orfield/core/grid.hpp"
#include "orfield/core/or_field.hpp"
#include "orfield/core/path.hpp"
#include "orfield/core/typed_grid.hpp"
#include "orfield/export.hpp"
#include "orfield/observe/curve.hpp"

namespace orfield::observe {

struct InitialFieldParams {
  bool clip_distance = true;  // false: the paper's unclipped 1 - d / (min(rows, cols) / 2)
};

// Fills *field and *distance (either may be null) on `geometry` from the curve samples.
// An empty curve gives a zero field and a zero distance map.
ORFIELD_API void initialFieldFromCurve(const SampledCurve& curve,
                                       const core::GridGeometry& geometry,
                                       const InitialFieldParams& params, core::OrField* field,
                                       core::Grid<float>* distance);

// The "Ne." baseline: every cell takes the unit direction of the nearest raw route segment.
// A route of fewer than 2 distinct points gives a zero field.
ORFIELD_API core::OrField nearestSegmentField(const core::Path& route,
                                              const core::GridGeometry& geometry);

}  // namespace orfield::observe
