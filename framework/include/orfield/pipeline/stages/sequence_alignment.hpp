// The paper's evaluation alignment of the route (observation.route_alignment: dtw) needs the
// whole trajectory before the first frame is observed: this pre-pass streams a fresh driver once
// (pose-only reads where the driver honours them: plugin/frame_access.hpp),
// aligns the ego trajectory (map frame) with the OSM route by DTW, and hands the observer the
// matched route index of every frame index.
#pragma once

#include <spdlog/logger.h>

#include "orfield/core/status.hpp"
#include "orfield/export.hpp"
#include "orfield/observe/observer.hpp"
#include "orfield/plugin/driver.hpp"

namespace orfield::pipeline {

// Streams `fresh_driver` to its end. A sequence without a route or frames leaves the observer
// unchanged (its causal localiser applies); a driver error stops with the error. A route whose
// median distance from the trajectory exceeds observe::kMaxMedianRouteDistance_m is an error
// naming the distance (observe/route_fit.hpp).
ORFIELD_API core::Status alignRouteByDtw(plugin::Driver& fresh_driver, observe::Observer* observer,
                                         spdlog::logger& logger);

}  // namespace orfield::pipeline
