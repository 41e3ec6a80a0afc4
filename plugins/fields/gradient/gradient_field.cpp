// gradient (Gr. / Gr.'): the paper's label field used as a baseline. Inside free space the
// perpendicular of the EDT gradient (parallel to the road edges), signed by the Dijkstra
// direction towards the local target; outside, back towards free space.
#include "orfield/observe/field_builders.hpp"
#include "orfield/observe/field_source_common.hpp"
#include "orfield/plugin/register.hpp"

namespace orfield_gradient {

using orfield::core::Status;

class GradientFieldSource : public orfield::plugin::FieldSource {
 public:
  Status configure(const orfield::plugin::PluginContext& context) override {
    options_.fill_ridges = context.params["fill_ridges"].as<bool>();
    return common_.configure(context.params);
  }

  Status compute(const orfield::core::Observation& obs, orfield::core::OrField* field) override {
    if (field == nullptr) return orfield::core::invalidArgument("field must not be null");
    const auto free = common_.requireFreeSpace(obs, "gradient");
    if (!free) return free.status();
    const auto target = orfield::observe::routeTarget(obs, **free, "gradient");
    if (!target) return target.status();
    *field = orfield::observe::gradientField(**free, {*target}, options_).field;
    common_.postProcess(field);
    return Status::ok();
  }

 private:
  orfield::observe::FreeSpaceFieldParams common_;  // observation, uniform_filter_size
  orfield::observe::GradientFieldOptions options_;
};

}  // namespace orfield_gradient

ORFIELD_REGISTER_FIELD_SOURCE(
    orfield_gradient::GradientFieldSource, "gradient",
    "Gr./Gr.': EDT-gradient field along the free space, signed to the target");
