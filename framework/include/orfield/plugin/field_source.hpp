// FieldSource: a plugin that turns an Observation into an OrField (forward-pointing vectors of
// length <= 1 on the observation's grid).
#pragma once

#include "orfield/core/observation.hpp"
#include "orfield/core/or_field.hpp"
#include "orfield/plugin/plugin_base.hpp"

namespace orfield::plugin {

class ORFIELD_API FieldSource : public PluginBase {
 public:
  // Writes the field for `observation` into *field (resized to observation.geometry).
  virtual core::Status compute(const core::Observation& observation, core::OrField* field) = 0;
};

}  // namespace orfield::plugin
