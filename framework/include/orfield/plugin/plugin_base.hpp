// PluginBase: what every plugin kind shares. configure() is called once, right after creation,
// with the plugin's context; a plugin that returns an error is destroyed and never used.
#pragma once

#include "orfield/core/status.hpp"
#include "orfield/export.hpp"
#include "orfield/plugin/plugin_context.hpp"

namespace orfield::plugin {

class ORFIELD_API PluginBase {
 public:
  virtual ~PluginBase();
  virtual core::Status configure(const PluginContext& context) = 0;
};

}  // namespace orfield::plugin
