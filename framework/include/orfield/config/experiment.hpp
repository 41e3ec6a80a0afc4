// Experiment: a parsed, validated experiment config. It names a driver, field sources and
// planners by id, each with `plugin:` (the type) and its parameters, Nav2-style, an
// `ablation:` list of (field, planner) pairs or `all`, and the `observation:` and `evaluation:`
// settings of the runner. Loading merges each plugin's defaults
// under the experiment and validates against the plugin's schema (docs/config.md).
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "orfield/core/expected.hpp"
#include "orfield/export.hpp"
#include "orfield/plugin/plugin_host.hpp"
#include "orfield/plugin/plugin_kind.hpp"

namespace orfield::config {

struct PluginSpec {
  std::string id;    // e.g. "RRT"
  std::string type;  // e.g. "field_rrt_star"
  plugin::PluginKind kind = plugin::PluginKind::kPlanner;
  YAML::Node params;     // effective: defaults merged under the experiment, validated
  std::string location;  // "file:line:col" of the id in the experiment
};

struct ORFIELD_API Experiment {
  std::filesystem::path file;
  std::string name;
  std::string description;
  std::uint64_t seed = 0;
  std::vector<std::filesystem::path> plugin_paths;  // absolute
  std::optional<PluginSpec> driver;
  std::vector<PluginSpec> fields;
  std::vector<PluginSpec> planners;
  // (field id, planner id); the field id `none` runs a field-free planner (e.g. Modular RRT*).
  std::vector<std::pair<std::string, std::string>> ablation;
  YAML::Node observation;  // `observation:` (observe::ObserverParams), validated; null = defaults
  YAML::Node evaluation;   // `evaluation:` (pipeline::EvaluationSettings), validated
  YAML::Node drive;        // `drive:` (pipeline::DriveSettings, `orfield drive`), validated

  const PluginSpec* findField(const std::string& id) const;
  const PluginSpec* findPlanner(const std::string& id) const;
  // The ablation's method name of a pair: "field/planner", or the planner id for `none`.
  static std::string methodName(const std::string& field, const std::string& planner);
};

// Reads `file`, adds its plugin_paths to the host, scans the host, then validates every block.
// All problems are reported together in one Status, each as "file:line:col: key.path: message".
ORFIELD_API core::Expected<Experiment> loadExperiment(const std::filesystem::path& file,
                                                      plugin::PluginHost& host);

// The effective experiment as YAML (every plugin block with all of its parameters).
ORFIELD_API YAML::Node effectiveConfig(const Experiment& experiment);
ORFIELD_API std::string effectiveConfigText(const Experiment& experiment);

// A context for the spec, ready for PluginHost::create*.
ORFIELD_API plugin::PluginContext makeContext(const Experiment& experiment, const PluginSpec& spec,
                                              const std::shared_ptr<spdlog::logger>& logger);

}  // namespace orfield::config
