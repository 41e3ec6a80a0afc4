#include "orfield/pipeline/stages/method_step.hpp"

#include <cmath>

namespace orfield::pipeline {

std::string_view stepStatusName(StepStatus status) {
  switch (status) {
    case StepStatus::kOk:
      return "ok";
    case StepStatus::kReadFailed:
      return "read_failed";
    case StepStatus::kObserveFailed:
      return "observe_failed";
    case StepStatus::kFieldFailed:
      return "field_failed";
    case StepStatus::kPlanFailed:
      return "plan_failed";
    case StepStatus::kEmptyPath:
      return "empty_path";
  }
  return "unknown";
}

std::string MethodOutcome::rowStatus() const {
  if (ok()) return std::string(plugin::planStatusName(result.debug.status));
  return std::string(stepStatusName(status));
}

core::Status MethodOutcome::failure(const MethodStep& step) const {
  switch (status) {
    case StepStatus::kOk:
      return core::Status::ok();
    case StepStatus::kReadFailed:
      return error.withContext("read");
    case StepStatus::kObserveFailed:
      return error.withContext("observation");
    case StepStatus::kFieldFailed:
      return error.withContext("field " + step.field);
    case StepStatus::kPlanFailed:
    case StepStatus::kEmptyPath:
      return error.withContext("planner " + step.planner);
  }
  return error;
}

MethodOutcome failedBeforeMethod(StepStatus status, core::Status error) {
  MethodOutcome out;
  out.status = status;
  out.error = std::move(error);
  return out;
}

MethodOutcome runMethod(const PluginSet& plugins, const MethodStep& step,
                        const core::Observation& observation, const FrameFields& fields) {
  return runMethod(plugins.planner(step.planner), step, observation, fields);
}

MethodOutcome runMethod(plugin::Planner* planner, const MethodStep& step,
                        const core::Observation& observation, const FrameFields& fields) {
  MethodOutcome out;
  if (step.field != "none") {
    const auto it = fields.find(step.field);
    if (it == fields.end()) {
      out.status = StepStatus::kFieldFailed;
      out.error = core::internalError("field '" + step.field + "' was not computed on this frame");
      return out;
    }
    out.field = &it->second;
    out.field_ms = out.field->ms;
    if (!out.field->status.isOk()) {
      out.status = StepStatus::kFieldFailed;
      out.error = out.field->status;
      return out;
    }
  }
  if (!planner) {
    out.status = StepStatus::kPlanFailed;
    out.error = core::notFound("planner '" + step.planner + "' is not in the run's plugin set");
    return out;
  }
  PlanOutcome plan = planOn(*planner, observation, out.field ? &out.field->field : nullptr,
                            step.time_budget_ms, step.seed, step.state);
  out.plan_ms = plan.ms;
  if (!plan.status.isOk()) {
    out.status = StepStatus::kPlanFailed;
    out.error = plan.status;
    return out;
  }
  out.result = std::move(plan.result);
  if (out.result.path.size() < 2) {
    out.status = StepStatus::kEmptyPath;
    out.error =
        core::internalError("a path of " + std::to_string(out.result.path.size()) + " points");
  }
  return out;
}

std::vector<std::string> fieldIdsOf(const std::string& field) {
  return field == "none" ? std::vector<std::string>{} : std::vector<std::string>{field};
}

core::Trajectory trajectoryOf(const core::Path& path, double available_s) {
  core::Trajectory t;
  const std::size_t n = path.points.size();
  t.poses.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector2d d =
        k + 1 < n ? path.points[k + 1] - path.points[k]
                  : (n > 1 ? path.points[k] - path.points[k - 1] : Eigen::Vector2d(1.0, 0.0));
    t.poses.push_back({path.points[k].x(), path.points[k].y(), std::atan2(d.y(), d.x())});
  }
  t.stamps_s.assign(n, available_s);
  return t;
}

}  // namespace orfield::pipeline
