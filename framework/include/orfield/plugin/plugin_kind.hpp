// The kinds of plugin the host knows, and their names in manifests and configs.
#pragma once

#include <optional>
#include <string_view>

#include "orfield/export.hpp"

namespace orfield::plugin {

enum class PluginKind { kFieldSource, kPlanner, kDriver };

ORFIELD_API std::string_view pluginKindName(PluginKind kind);  // "field_source", ...
ORFIELD_API std::optional<PluginKind> parsePluginKind(std::string_view name);

}  // namespace orfield::plugin
