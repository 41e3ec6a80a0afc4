// nearest (Ne.): every cell takes the unit direction of the nearest raw segment of the local OSM
// route window; no free space, no curve. The paper's simplest baseline.
#include "orfield/observe/field_builders.hpp"
#include "orfield/observe/initial_field.hpp"
#include "orfield/plugin/register.hpp"

namespace orfield_nearest {

using orfield::core::Status;

struct Params {
  int uniform_filter_size = 1;
  Status validate() const {
    if (uniform_filter_size < 1 || uniform_filter_size % 2 == 0) {
      return orfield::core::invalidArgument(
          "uniform_filter_size = " + std::to_string(uniform_filter_size) +
          " must be an odd number >= 1");
    }
    return Status::ok();
  }
};

class NearestField : public orfield::plugin::FieldSource {
 public:
  Status configure(const orfield::plugin::PluginContext& context) override {
    params_.uniform_filter_size = context.params["uniform_filter_size"].as<int>();
    return params_.validate();
  }

  Status compute(const orfield::core::Observation& obs, orfield::core::OrField* field) override {
    if (field == nullptr) return orfield::core::invalidArgument("field must not be null");
    if (obs.route_window.size() < 2) {
      return orfield::core::failedPrecondition(
          "nearest: the observation has no local route window (needs >= 2 points)");
    }
    *field = orfield::observe::nearestSegmentField(obs.route_window, obs.geometry);
    orfield::observe::uniformFilter(field, params_.uniform_filter_size);
    return Status::ok();
  }

 private:
  Params params_;
};

}  // namespace orfield_nearest

ORFIELD_REGISTER_FIELD_SOURCE(orfield_nearest::NearestField, "nearest",
                              "Ne.: direction of the nearest raw OSM route segment");
