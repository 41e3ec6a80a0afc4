// Shared parts of the free-space field sources (the dijkstra, gradient and masked plugins): their
// common parameters (`observation`: partial | full, `uniform_filter_size`), reading and validating
// them, picking the observation's free space, the local target of the route window, and the
// uniform-filter post-step. Each plugin keeps only what is specific to it.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>

#include "orfield/core/expected.hpp"
#include "orfield/core/observation.hpp"
#include "orfield/core/or_field.hpp"
#include "orfield/core/status.hpp"
#include "orfield/export.hpp"

namespace orfield::observe {

struct ORFIELD_API FreeSpaceFieldParams {
  std::string observation = "partial";  // partial: Observation::free_space; full: full_free_space
  int uniform_filter_size = 1;          // post-step uniform filter, odd; 1 = off

  // Reads `observation` and `uniform_filter_size` from a plugin's (schema-merged) parameters,
  // then validates them.
  core::Status configure(const YAML::Node& params);
  // observation is partial or full; uniform_filter_size is odd and >= 1.
  core::Status validate() const;

  bool full() const { return observation == "full"; }
  // The free space these parameters select; null when the observation has none.
  const core::Grid<std::uint8_t>* freeSpace(const core::Observation& obs) const;
  // The selected free space, or a failed precondition "<source>: the observation has no ..."
  // that names what is missing.
  core::Expected<const core::Grid<std::uint8_t>*> requireFreeSpace(const core::Observation& obs,
                                                                   const std::string& source) const;
  // The post-step: the planners' uniform filter of size uniform_filter_size.
  void postProcess(core::OrField* field) const;
};

// The local target of the target-based sources: the free cell nearest the last point of the
// route window. Failed precondition "<source>: ..." without a route window or free cell.
ORFIELD_API core::Expected<core::CellIndex> routeTarget(const core::Observation& obs,
                                                        const core::Grid<std::uint8_t>& free,
                                                        const std::string& source);

}  // namespace orfield::observe
