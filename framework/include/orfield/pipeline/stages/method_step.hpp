// The method step: one (field, planner) method on one frame, as every runner (ablate,
// robustness, drive, serve) takes it. Given the frame's observation (ego frame, the observation's
// grid) and its computed fields (frame_stages.hpp: computeFields), runMethod takes the pair's
// field, calls the planner with the run's time budget [ms], the frame's seed and the pair's state
// slot (planOn), and returns one MethodOutcome with one status vocabulary:
//   ok              the planner gave a path to follow (>= 2 points, ego frame [m])
//   read_failed     the driver could not read the frame (FrameStream's read failures)
//   observe_failed  the observer could not build the frame's observation
//   field_failed    the pair's field source returned an error
//   plan_failed     the planner returned an error
//   empty_path      the planner returned ok but fewer than 2 points (nothing to follow)
// A failure is a value of the outcome, never the run's. An ok outcome keeps the planner's own
// PlanStatus (exact_solution, approximate_solution, ...) as its detail: result rows spell an ok
// step by that name (rowStatus). The one path-to-trajectory conversion (trajectoryOf) is here
// too, for the runners that send a plan to a driver (drive, serve).
#pragma once

#include <any>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "orfield/core/observation.hpp"
#include "orfield/core/path.hpp"
#include "orfield/core/status.hpp"
#include "orfield/export.hpp"
#include "orfield/pipeline/stages/frame_stages.hpp"
#include "orfield/pipeline/stages/plugin_set.hpp"
#include "orfield/plugin/planner.hpp"

namespace orfield::pipeline {

enum class StepStatus { kOk, kReadFailed, kObserveFailed, kFieldFailed, kPlanFailed, kEmptyPath };

// ok, read_failed, observe_failed, field_failed, plan_failed, empty_path.
ORFIELD_API std::string_view stepStatusName(StepStatus status);

// One method on one frame: the pair and what its planner call takes.
struct MethodStep {
  std::string field = "none";  // the pair's field id (`none`: field-free)
  std::string planner;         // the pair's planner id
  double time_budget_ms = 100.0;
  std::uint64_t seed = 0;     // the frame's seed (experiment seed + frame or case index)
  std::any* state = nullptr;  // the pair's PlanRequest::state slot (PairStates); null: none
};

struct ORFIELD_API MethodOutcome {
  StepStatus status = StepStatus::kOk;
  core::Status error;         // what failed (the stage's own status); ok for ok
  plugin::PlanResult result;  // the planner's result (ok and empty_path)
  // The pair's field on this frame, into the FrameFields given to runMethod (valid while they
  // are); null when field-free or not reached.
  const FieldResult* field = nullptr;
  double field_ms = 0.0;  // the field's compute time (0 when field-free)
  double plan_ms = 0.0;   // the plan() call's wall time (0 when not called)

  bool ok() const { return status == StepStatus::kOk; }
  // The status word of a result row: the planner's PlanStatus name for an ok step, else the
  // step's status name.
  std::string rowStatus() const;
  // The failure with its stage as context ("read: ", "observation: ", "field <id>: ",
  // "planner <id>: "); ok for ok.
  core::Status failure(const MethodStep& step) const;
};

// The outcome of a frame that never reached its method: read_failed or observe_failed.
ORFIELD_API MethodOutcome failedBeforeMethod(StepStatus status, core::Status error);

// The method on the frame: its field from `fields` (computed for its field id unless `none`),
// then its planner (the PluginSet's instance of step.planner). Never throws; every failure is
// the outcome's status.
ORFIELD_API MethodOutcome runMethod(const PluginSet& plugins, const MethodStep& step,
                                    const core::Observation& observation,
                                    const FrameFields& fields);
// The same with the planner instance given (null: plan_failed naming step.planner).
ORFIELD_API MethodOutcome runMethod(plugin::Planner* planner, const MethodStep& step,
                                    const core::Observation& observation,
                                    const FrameFields& fields);

// The field ids `computeFields` needs for one method alone: none for `none`, else its field.
ORFIELD_API std::vector<std::string> fieldIdsOf(const std::string& field);

// A path (ego frame [m]) as the trajectory a driver follows: one pose per point, its heading
// along the path (the direction to the next point; the last point keeps the last segment's; a
// single point faces +x), and one stamp per pose, each the time the plan becomes available
// [s, the frames' clock]. An empty path gives the empty trajectory (a stop).
ORFIELD_API core::Trajectory trajectoryOf(const core::Path& path, double available_s);

}  // namespace orfield::pipeline
