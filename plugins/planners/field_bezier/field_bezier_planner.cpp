// field_bezier: the paper's Field-Bezier planner as a plugin; the algorithm is
// orfield::plan::planFieldBezier (framework/src/plan/field_bezier.cpp).
#include "orfield/plan/field_bezier.hpp"
#include "orfield/plugin/register.hpp"

namespace orfield_field_bezier {

using orfield::core::Status;

class FieldBezierPlanner : public orfield::plugin::Planner {
 public:
  Status configure(const orfield::plugin::PluginContext& context) override {
    const YAML::Node& p = context.params;
    params_.radius_m = p["radius_m"].as<double>();
    params_.control_ratio = p["control_ratio"].as<double>();
    params_.segments = p["segments"].as<int>();
    params_.use_start_heading = p["use_start_heading"].as<bool>();
    params_.obstacle_weight = p["obstacle_weight"].as<double>();
    params_.record_candidates = p["record_candidates"].as<bool>();
    return params_.validate().withContext("planners." + context.id);
  }

  Status plan(const orfield::plugin::PlanRequest& request,
              orfield::plugin::PlanResult* result) override {
    return orfield::plan::planFieldBezier(request, params_, result);
  }

 private:
  orfield::plan::FieldBezierParams params_;
};

}  // namespace orfield_field_bezier

ORFIELD_REGISTER_PLANNER(orfield_field_bezier::FieldBezierPlanner, "field_bezier",
                         "Field-Bezier: least-energy cubic Bezier to the planning circle");
