#include "orfield/plugin/plugin_kind.hpp"

#include "orfield/plugin/driver.hpp"
#include "orfield/plugin/planner.hpp"

namespace orfield::plugin {

std::string_view pluginKindName(PluginKind kind) {
  switch (kind) {
    case PluginKind::kFieldSource:
      return "field_source";
    case PluginKind::kPlanner:
      return "planner";
    case PluginKind::kDriver:
      return "driver";
  }
  return "unknown";
}

std::optional<PluginKind> parsePluginKind(std::string_view name) {
  if (name == "field_source") return PluginKind::kFieldSource;
  if (name == "planner") return PluginKind::kPlanner;
  if (name == "driver") return PluginKind::kDriver;
  return std::nullopt;
}

std::string_view planStatusName(PlanStatus status) {
  switch (status) {
    case PlanStatus::kExactSolution:
      return "exact_solution";
    case PlanStatus::kApproximateSolution:
      return "approximate_solution";
    case PlanStatus::kTimeout:
      return "timeout";
    case PlanStatus::kInvalidStart:
      return "invalid_start";
    case PlanStatus::kInvalidInput:
      return "invalid_input";
    case PlanStatus::kNoSolution:
      return "no_solution";
  }
  return "unknown";
}

// Key functions: the vtables and type info of the interfaces live in the framework library.
PluginBase::~PluginBase() = default;

core::Status Driver::command(const core::Trajectory& /*planned*/) {
  return {core::StatusCode::kUnimplemented, "this driver runs open loop and takes no commands"};
}

std::int64_t Driver::frameCount() const { return -1; }

core::Status Driver::seek(std::int64_t /*index*/) {
  return {core::StatusCode::kUnimplemented, "this driver streams its frames and cannot seek"};
}

core::Status Driver::publish(const CycleReport& /*report*/) { return core::Status::ok(); }

}  // namespace orfield::plugin
