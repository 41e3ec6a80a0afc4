// initial (IOr.): the initial orientation field, the tangent of the nearest point of the route
// curve (the network's input channel, used as a field without any network).
#include "orfield/observe/initial_field.hpp"
#include "orfield/observe/curve.hpp"
#include "orfield/observe/field_builders.hpp"
#include "orfield/plugin/register.hpp"

namespace orfield_initial {

using orfield::core::Status;

struct Params {
  std::string curve = "observation";  // observation | paper_quadratic | piecewise_cubic
  int uniform_filter_size = 1;
  Status validate() const {
    if (curve != "observation" && !orfield::observe::parseCurveKind(curve)) {
      return orfield::core::invalidArgument(
          "curve = '" + curve + "' is not one of: observation, paper_quadratic, piecewise_cubic");
    }
    if (uniform_filter_size < 1 || uniform_filter_size % 2 == 0) {
      return orfield::core::invalidArgument(
          "uniform_filter_size = " + std::to_string(uniform_filter_size) +
          " must be an odd number >= 1");
    }
    return Status::ok();
  }
};

class InitialField : public orfield::plugin::FieldSource {
 public:
  Status configure(const orfield::plugin::PluginContext& context) override {
    params_.curve = context.params["curve"].as<std::string>();
    params_.uniform_filter_size = context.params["uniform_filter_size"].as<int>();
    return params_.validate();
  }

  Status compute(const orfield::core::Observation& obs, orfield::core::OrField* field) override {
    if (field == nullptr) return orfield::core::invalidArgument("field must not be null");
    if (params_.curve == "observation") {
      if (!obs.initial_field) {
        return orfield::core::failedPrecondition(
            "initial: the observation has no initial field (no route window?)");
      }
      *field = *obs.initial_field;
    } else {
      orfield::observe::CurveParams cp;
      cp.kind = *orfield::observe::parseCurveKind(params_.curve);
      auto curve = orfield::observe::fitCurve(obs.route_window, cp);
      if (!curve) return curve.status().withContext("initial");
      orfield::observe::initialFieldFromCurve(*curve, obs.geometry, {}, field, nullptr);
    }
    orfield::observe::uniformFilter(field, params_.uniform_filter_size);
    return Status::ok();
  }

 private:
  Params params_;
};

}  // namespace orfield_initial

ORFIELD_REGISTER_FIELD_SOURCE(orfield_initial::InitialField, "initial",
                              "IOr.: tangent of the nearest point of the route curve");
