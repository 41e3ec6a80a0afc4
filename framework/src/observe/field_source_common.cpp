#include "orfield/observe/field_source_common.hpp"

#include "orfield/observe/field_builders.hpp"

namespace orfield::observe {

core::Status FreeSpaceFieldParams::configure(const YAML::Node& params) {
  observation = params["observation"].as<std::string>();
  uniform_filter_size = params["uniform_filter_size"].as<int>();
  return validate();
}

core::Status FreeSpaceFieldParams::validate() const {
  if (observation != "partial" && observation != "full") {
    return core::invalidArgument("observation = '" + observation +
                                 "' is not one of: partial, full");
  }
  if (uniform_filter_size < 1 || uniform_filter_size % 2 == 0) {
    return core::invalidArgument("uniform_filter_size = " + std::to_string(uniform_filter_size) +
                                 " must be an odd number >= 1");
  }
  return core::Status::ok();
}

const core::Grid<std::uint8_t>* FreeSpaceFieldParams::freeSpace(
    const core::Observation& obs) const {
  const auto& free = full() ? obs.full_free_space : obs.free_space;
  return free ? &*free : nullptr;
}

core::Expected<const core::Grid<std::uint8_t>*> FreeSpaceFieldParams::requireFreeSpace(
    const core::Observation& obs, const std::string& source) const {
  if (const auto* free = freeSpace(obs)) return free;
  if (full()) {
    return core::failedPrecondition(
        source +
        ": the observation has no full-observation free space (needs the driver's ground truth: "
        "past and future scans, e.g. sim full_observation_scans or replay ground_truth)");
  }
  // free_space: labels on scans without semantic labels also ends here: name both ways out.
  return core::failedPrecondition(
      source +
      ": the observation has no free space: observation.free_space must be labels (needs scans "
      "with semantic labels; a scan without them gives none) or geometric (any scan)");
}

void FreeSpaceFieldParams::postProcess(core::OrField* field) const {
  uniformFilter(field, uniform_filter_size);
}

core::Expected<core::CellIndex> routeTarget(const core::Observation& obs,
                                            const core::Grid<std::uint8_t>& free,
                                            const std::string& source) {
  if (obs.route_window.empty()) {
    return core::failedPrecondition(source + ": the observation has no route window");
  }
  const auto target = nearestFreeCell(free, obs.geometry.cellOf(obs.route_window.points.back()));
  if (!target) return core::failedPrecondition(source + ": the free space is empty");
  return *target;
}

}  // namespace orfield::observe
