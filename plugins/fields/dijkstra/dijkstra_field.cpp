// dijkstra (Di. / Di.'): 8-connected grid Dijkstra from the local target (the free cell nearest
// the last point of the route window) over free space; every reached cell points along its
// shortest path. With observation: full it reads the oracle free space (Di.').
#include "orfield/observe/field_builders.hpp"
#include "orfield/plugin/register.hpp"

namespace orfield_dijkstra {

using orfield::core::Status;

struct Params {
  std::string observation = "partial";
  bool outside_back_in = true;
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

class DijkstraField : public orfield::plugin::FieldSource {
 public:
  Status configure(const orfield::plugin::PluginContext& context) override {
    params_.observation = context.params["observation"].as<std::string>();
    params_.outside_back_in = context.params["outside_back_in"].as<bool>();
    params_.uniform_filter_size = context.params["uniform_filter_size"].as<int>();
    return params_.validate();
  }

  Status compute(const orfield::core::Observation& obs, orfield::core::OrField* field) override {
    if (field == nullptr) return orfield::core::invalidArgument("field must not be null");
    const bool full = params_.observation == "full";
    const auto& free = full ? obs.full_free_space : obs.free_space;
    if (!free) {
      return orfield::core::failedPrecondition(
          std::string("dijkstra: the observation has no ") +
          (full ? "full-observation free space (needs ground truth)" : "free space") +
          " (set observation.free_space)");
    }
    if (obs.route_window.empty()) {
      return orfield::core::failedPrecondition("dijkstra: the observation has no route window");
    }
    const auto target = orfield::observe::nearestFreeCell(
        *free, obs.geometry.cellOf(obs.route_window.points.back()));
    if (!target) return orfield::core::failedPrecondition("dijkstra: the free space is empty");
    *field = orfield::observe::dijkstraField(*free, {*target}, params_.outside_back_in);
    orfield::observe::uniformFilter(field, params_.uniform_filter_size);
    return Status::ok();
  }

 private:
  Params params_;
};

}  // namespace orfield_dijkstra

ORFIELD_REGISTER_FIELD_SOURCE(
    orfield_dijkstra::DijkstraField, "dijkstra",
    "Di./Di.': shortest-path direction to the local target over free space");
