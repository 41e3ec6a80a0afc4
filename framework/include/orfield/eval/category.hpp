// Manoeuvre categories of a frame, from the local OSM route's heading change (the reference's
// rdp_instruction rule): |delta| < 45 deg keep straight; 45-135 deg turn left/right; >= 135 deg
// U-turn left/right. Left is counter-clockwise (REP-103). Every result table is also split by
// these.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "orfield/core/observation.hpp"
#include "orfield/core/path.hpp"
#include "orfield/export.hpp"

namespace orfield::eval {

enum class Category { kKeepStraight, kTurnLeft, kTurnRight, kUTurnLeft, kUTurnRight };

ORFIELD_API std::string_view categoryName(Category category);  // "keep_straight", ...

// The category of a route window (ego frame, driving order); `ego_index` is the window index of
// the point matched to the ego. The heading change runs from the first RDP vertex at or after the
// ego to the last RDP segment. Windows with fewer than two distinct points keep straight.
ORFIELD_API Category categorizeRoute(const core::Path& route_window, std::size_t ego_index,
                                     double rdp_epsilon_m = 1.0);

// The category name of an observation's route window at its matched point, as every result row
// records it; "unknown" when the window has fewer than two points.
ORFIELD_API std::string observationCategory(const core::Observation& observation);

// The same rule on a heading change [rad] (wrapped to (-pi, pi]).
ORFIELD_API Category categorizeHeadingChange(double delta_rad);

}  // namespace orfield::eval
