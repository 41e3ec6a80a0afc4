// PluginContext: everything a plugin gets from the host when it is configured: its id, its
// effective parameters (defaults merged under the experiment and validated against its schema),
// its logger and a way to reach other configured instances. Plugins never use global registries.
#pragma once

#include <spdlog/logger.h>
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "orfield/core/expected.hpp"

namespace orfield::plugin {

class FieldSource;
class Planner;

struct PluginContext {
  std::string id;                          // the experiment's id, e.g. "RRT"
  std::string type;                        // the plugin type, e.g. "field_rrt_star"
  YAML::Node params;                       // effective parameters (a map; never null)
  std::shared_ptr<spdlog::logger> logger;  // never null when created by the host
  std::filesystem::path config_dir;        // relative paths in params resolve against this
  std::uint64_t seed = 0;                  // experiment seed, for deterministic plugins

  // Other instances of the same experiment by id (wrappers such as `masked`); unset = none.
  std::function<core::Expected<std::shared_ptr<FieldSource>>(const std::string&)> field_source;
  std::function<core::Expected<std::shared_ptr<Planner>>(const std::string&)> planner;
};

}  // namespace orfield::plugin
