// Field-Bezier (paper §III-C, method-reference §5.3): one cubic Bezier from the start pose to
// every cell of the planning circle, start tangent = the vehicle heading, end tangent = the field
// at the end cell, control points at control_ratio x chord; the least field energy wins. Metres.
#pragma once

#include <string>

#include "orfield/core/status.hpp"
#include "orfield/export.hpp"
#include "orfield/plugin/planner.hpp"

namespace orfield::plan {

struct ORFIELD_API FieldBezierParams {
  double radius_m = 20.0;            // planning circle radius [m]
  double control_ratio = 1.0 / 3.0;  // control point distance / chord length
  int segments = 32;                 // polyline pieces per curve (energy is exact on them)
  bool use_start_heading = true;     // false: tangent +x whatever the yaw (the reference code)
  double obstacle_weight = 0.0;      // energy per non-drivable cell when free space exists
  bool record_candidates = true;     // keep every candidate in the debug record (for pictures)

  core::Status validate() const;
};

// Plans on request.field (required) from request.start; request.observation's free_space is
// used when obstacle_weight > 0. Respects request.time_budget_ms (at least one candidate is
// always scored). debug.energy is FieldEnergy::path() of the returned path.
ORFIELD_API core::Status planFieldBezier(const plugin::PlanRequest& request,
                                         const FieldBezierParams& params,
                                         plugin::PlanResult* result);

}  // namespace orfield::plan
