// template: the smallest complete orfield planner. It drives straight ahead along the start
// heading and reports the path's field energy. Copy this folder to start a planner
// (docs/writing-a-plugin.md); plugins/template_field and plugins/template_driver are the field
// source and driver to copy.
#include <chrono>
#include <cmath>
#include <string>

#include "orfield/plan/field_energy.hpp"
#include "orfield/plugin/register.hpp"

namespace orfield_template {

using orfield::core::Status;

// Parameters as a plain struct with defaults and a validate() that names the bad value.
struct Params {
  double length_m = 20.0;
  double step_m = 0.5;

  Status validate() const {
    if (!(length_m > 0.0))
      return orfield::core::invalidArgument("length_m = " + std::to_string(length_m) +
                                            " must be > 0");
    if (!(step_m > 0.0))
      return orfield::core::invalidArgument("step_m = " + std::to_string(step_m) + " must be > 0");
    return Status::ok();
  }
};

class StraightPlanner : public orfield::plugin::Planner {
 public:
  Status configure(const orfield::plugin::PluginContext& context) override {
    // The host has merged the schema's defaults and validated types and ranges already.
    params_.length_m = context.params["length_m"].as<double>();
    params_.step_m = context.params["step_m"].as<double>();
    logger_ = context.logger;
    return params_.validate();
  }

  Status plan(const orfield::plugin::PlanRequest& request,
              orfield::plugin::PlanResult* result) override {
    if (result == nullptr) return orfield::core::invalidArgument("result must not be null");
    const auto t0 = std::chrono::steady_clock::now();
    const orfield::core::Pose2& s = request.start;
    if (!std::isfinite(s.x) || !std::isfinite(s.y) || !std::isfinite(s.yaw)) {
      result->debug.status = orfield::plugin::PlanStatus::kInvalidStart;
      return orfield::core::invalidArgument("start pose is not finite");
    }
    result->path.points.clear();
    const int n = static_cast<int>(std::floor(params_.length_m / params_.step_m));
    for (int i = 0; i <= n; ++i) {
      result->path.points.push_back(s.translation() + s.heading() * (i * params_.step_m));
    }
    result->debug.status = orfield::plugin::PlanStatus::kExactSolution;
    result->debug.iterations = 1;
    // The path's field energy (paper III-C, unitless; lower = better aligned with the field):
    // what the runner's tables compare. Only on a valid field: a planner claims no energy from
    // a missing or broken one.
    result->debug.energy = 0.0;
    if (request.field != nullptr && request.field->validate().isOk())
      result->debug.energy = orfield::plan::FieldEnergy(*request.field).path(result->path);
    result->debug.time_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return Status::ok();
  }

 private:
  Params params_;
  std::shared_ptr<spdlog::logger> logger_;
};

}  // namespace orfield_template

ORFIELD_REGISTER_PLANNER(orfield_template::StraightPlanner, "template",
                         "Straight path ahead: the smallest complete planner plugin, to copy");
