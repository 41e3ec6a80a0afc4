// Planner: a plugin that plans a local path from the ego pose, usually along an OrField.
// Every planner is anytime: it returns its best path when `time_budget_ms` runs out, and fills a
// typed debug record that the evaluator logs and the viz code draws.
//
// State across frames: a planner that needs its own past (the segmentation baseline's temporal
// window) keeps it in `PlanRequest::state`, a scratch slot the runner owns, one per (field,
// planner) pair, cleared (reset to an empty std::any) at the start of each sequence, each drive
// and each robustness case. The planner stores whatever type it likes there; it must treat an
// empty slot, or one holding another type, as "no history". A null `state` means the caller
// keeps no history (a one-off call): the planner then plans as on the first frame. Nothing else
// may carry state between calls: an instance is shared by every pair that names it.
#pragma once

#include <any>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "orfield/core/observation.hpp"
#include "orfield/core/or_field.hpp"
#include "orfield/core/path.hpp"
#include "orfield/core/pose.hpp"
#include "orfield/plugin/plugin_base.hpp"

namespace orfield::plugin {

// Outcome of one planning call (modelled on OMPL's PlannerStatus).
enum class PlanStatus {
  kExactSolution,        // reached the goal region / planning circle
  kApproximateSolution,  // best effort, goal not reached
  kTimeout,              // budget ran out before any solution
  kInvalidStart,
  kInvalidInput,  // empty, NaN or mismatched field or observation
  kNoSolution,
};
ORFIELD_API std::string_view planStatusName(PlanStatus status);

struct PlanRequest {
  const core::Observation* observation = nullptr;  // may be null for field-only planners
  const core::OrField* field = nullptr;            // may be null for field-free planners
  core::Pose2 start;                               // ego frame: usually the origin, yaw 0
  double time_budget_ms = 100.0;
  std::uint64_t seed = 0;
  std::any* state = nullptr;  // per-pair scratch across frames, owned and cleared by the runner
};

struct PlanDebug {
  PlanStatus status = PlanStatus::kNoSolution;
  int iterations = 0;
  double time_ms = 0.0;
  double energy = std::numeric_limits<double>::quiet_NaN();  // field energy of the chosen path
  std::vector<core::Path> tree;                              // tree edges (sampling planners)
  std::vector<core::Path> candidates;                        // candidate paths (Field-Bezier)
  std::string note;                                          // e.g. "fell back to base path"
};

struct PlanResult {
  core::Path path;  // metric, ego frame, starting at the start pose
  PlanDebug debug;
};

class ORFIELD_API Planner : public PluginBase {
 public:
  virtual core::Status plan(const PlanRequest& request, PlanResult* result) = 0;
};

}  // namespace orfield::plugin
