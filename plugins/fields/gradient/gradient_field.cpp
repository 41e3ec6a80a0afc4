// gradient (Gr. / Gr.'): the paper's label field used as a baseline. Inside free space the
// perpendicular of the EDT gradient (parallel to the road edges), signed by the Dijkstra
// direction towards the local target; outside, back towards free space.
#include "orfield/observe/field_builders.hpp"
#include "orfield/plugin/register.hpp"

namespace orfield_gradient {

using orfield::core::Status;

struct Params {
  std::string observation = "partial";
  bool fill_ridges = true;
  int uniform_filter_size = 1;
  Status validate() const {
    if (observation != "partial" && observation != "full") {
      return orfield::core::invalidArgument("observation = '" + observation +
                                            "' is not one of: partial, full");
    }
    if (uniform_filter_size < 1 || uniform_filter_size % 2 == 0) {
      return orfield::core::invalidArgument(
          "uniform_filter_size = " + std::to_string(uniform_filter_size) +
          " must be an odd number >= 1");
    }
    return Status::ok();
  }
};

class GradientFieldSource : public orfield::plugin::FieldSource {
 public:
  Status configure(const orfield::plugin::PluginContext& context) override {
    params_.observation = context.params["observation"].as<std::string>();
    params_.fill_ridges = context.params["fill_ridges"].as<bool>();
    params_.uniform_filter_size = context.params["uniform_filter_size"].as<int>();
    return params_.validate();
  }

  Status compute(const orfield::core::Observation& obs, orfield::core::OrField* field) override {
    if (field == nullptr) return orfield::core::invalidArgument("field must not be null");
    const bool full = params_.observation == "full";
    const auto& free = full ? obs.full_free_space : obs.free_space;
    if (!free) {
      return orfield::core::failedPrecondition(
          std::string("gradient: the observation has no ") +
          (full ? "full-observation free space (needs ground truth)" : "free space") +
          " (set observation.free_space)");
    }
    if (obs.route_window.empty()) {
      return orfield::core::failedPrecondition("gradient: the observation has no route window");
    }
    const auto target = orfield::observe::nearestFreeCell(
        *free, obs.geometry.cellOf(obs.route_window.points.back()));
    if (!target) return orfield::core::failedPrecondition("gradient: the free space is empty");
    orfield::observe::GradientFieldOptions options;
    options.fill_ridges = params_.fill_ridges;
    *field = orfield::observe::gradientField(*free, {*target}, options).field;
    orfield::observe::uniformFilter(field, params_.uniform_filter_size);
    return Status::ok();
  }

 private:
  Params params_;
};

}  // namespace orfield_gradient

ORFIELD_REGISTER_FIELD_SOURCE(
    orfield_gradient::GradientFieldSource, "gradient",
    "Gr./Gr.': EDT-gradient field along the free space, signed to the target");
