// dijkstra (Di. / Di.'): 8-connected grid Dijkstra from the local target (the free cell nearest
// the last point of the route window) over free space; every reached cell points along its
// shortest path. With observation: full it reads the oracle free space (Di.').
#include "orfield/observe/field_builders.hpp"
#include "orfield/observe/field_source_common.hpp"
#include "orfield/plugin/register.hpp"

namespace orfield_dijkstra {

using orfield::core::Status;

class DijkstraField : public orfield::plugin::FieldSource {
 public:
  Status configure(const orfield::plugin::PluginContext& context) override {
    outside_back_in_ = context.params["outside_back_in"].as<bool>();
    return common_.configure(context.params);
  }

  Status compute(const orfield::core::Observation& obs, orfield::core::OrField* field) override {
    if (field == nullptr) return orfield::core::invalidArgument("field must not be null");
    const auto free = common_.requireFreeSpace(obs, "dijkstra");
    if (!free) return free.status();
    const auto target = orfield::observe::routeTarget(obs, **free, "dijkstra");
    if (!target) return target.status();
    *field = orfield::observe::dijkstraField(**free, {*target}, outside_back_in_);
    common_.postProcess(field);
    return Status::ok();
  }

 private:
  orfield::observe::FreeSpaceFieldParams common_;  // observation, uniform_filter_size
  bool outside_back_in_ = true;
};

}  // namespace orfield_dijkstra

ORFIELD_REGISTER_FIELD_SOURCE(
    orfield_dijkstra::DijkstraField, "dijkstra",
    "Di./Di.': shortest-path direction to the local target over free space");
