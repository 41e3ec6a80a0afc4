// Synthetic scene: one observation of a straight road ahead, built without a driver or a scan,
// for the checks that run every plugin once (the dry run `orfield run`, `orfield plugins check`).
// Ego frame (x forward, y left) on the given grid: the road |y| < 3.5 m is free space (partial and
// full observation), ground in the BEV up to 6 m, facades at 6-7 m, the OSM route window and its
// curve along +x from -20 m to +30 m, a forward initial field, a distance map falling from 1 on
// the route, and a source frame with that route and a straight driven future (ground truth).
#pragma once

#include "orfield/core/grid.hpp"
#include "orfield/core/observation.hpp"
#include "orfield/export.hpp"

namespace orfield::pipeline {

ORFIELD_API core::Observation straightRoadObservation(const core::GridGeometry& geometry);

}  // namespace orfield::pipeline
