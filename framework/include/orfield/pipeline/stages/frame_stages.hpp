// The per-frame stages every runner shares, after the observation is built: each field the
// methods use is computed once on the frame's observation (ego frame, the observation's grid) and
// shared by every planner on it; then each planner is called on its field with the run's time
// budget and the frame's seed. Failures are values: a failed field or plan is the row's status,
// never the run's. A planner's state across frames (PlanRequest::state) lives in the runner's
// PairStates, one slot per (field, planner) pair, cleared where a sequence, drive or robustness
// case starts. The runners call the planner through the method step
// (pipeline/stages/method_step.hpp: runMethod), which builds on these stages.
#pragma once

#include <spdlog/logger.h>

#include <any>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "orfield/core/observation.hpp"
#include "orfield/core/or_field.hpp"
#include "orfield/core/status.hpp"
#include "orfield/export.hpp"
#include "orfield/pipeline/stages/plugin_set.hpp"
#include "orfield/plugin/planner.hpp"

namespace orfield::pipeline {

struct FieldResult {
  core::OrField field;
  core::Status status;
  double ms = 0.0;  // wall time of the compute call
};
using FrameFields = std::map<std::string, FieldResult>;  // by field id

// Computes every field of `ids` on `observation`; a failure is logged as "<where>: field <id>:
// <status>" and kept in its FieldResult.
ORFIELD_API FrameFields computeFields(const PluginSet& plugins, const std::vector<std::string>& ids,
                                      const core::Observation& observation,
                                      const std::string& where, spdlog::logger& logger);

// The field of a pair: null for the field-free `none`.
ORFIELD_API const FieldResult* fieldOf(const FrameFields& fields, const std::string& id);

struct PlanOutcome {
  core::Status status;        // the plan() call's status
  plugin::PlanResult result;  // valid when status is ok
  double ms = 0.0;            // wall time of the plan() call
};

// One planner call on one field (null = field-free) of the frame; `state` is the pair's slot
// (null = no history kept).
ORFIELD_API PlanOutcome planOn(plugin::Planner& planner, const core::Observation& observation,
                               const core::OrField* field, double time_budget_ms,
                               std::uint64_t seed, std::any* state = nullptr);

// The planners' per-pair scratch slots of one runner, keyed by (field id, planner id). `of`
// creates an empty slot on first use; `clear` empties every slot (a new sequence, drive or case).
class ORFIELD_API PairStates {
 public:
  std::any* of(const std::string& field, const std::string& planner);
  void clear();

 private:
  std::map<std::pair<std::string, std::string>, std::any> slots_;
};

}  // namespace orfield::pipeline
