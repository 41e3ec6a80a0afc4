// Experiment check: what `orfield config validate` and the dry run add to the schema check of
// config::loadExperiment, so that a config that passes starts under `orfield ablate`. Static
// checks: every file or folder a parameter names (schema `path: true`) exists, the sim config a
// `sim` driver names loads as a sim config, and a wrapper's `source:` (field sources) or `base:`
// (planners) names an id of its section. Then every plugin the ablation pairs use and the driver
// are created and configured as the runner creates them (ids resolve, each plugin's own
// parameter checks run, data folders and model files open) and the driver's first frame is read
// (it must carry the OSM route). Each problem names the key path and, where the YAML reader
// knows it, file:line:col.
#pragma once

#include <spdlog/logger.h>

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "orfield/config/experiment.hpp"
#include "orfield/config/param_schema.hpp"
#include "orfield/export.hpp"
#include "orfield/pipeline/stages/plugin_set.hpp"
#include "orfield/plugin/plugin_host.hpp"

namespace orfield::pipeline {

using PairList = std::vector<std::pair<std::string, std::string>>;

// The plugins of `pairs` created in one PluginSet; when that fails, each pair is tried alone so
// that every failing plugin is listed (key path "fields.<id>" / "planners.<id>").
struct PairPlugins {
  std::optional<PluginSet> plugins;  // set when every pair's plugins were created
  std::vector<config::ValidationIssue> issues;
};
ORFIELD_API PairPlugins createPairPlugins(const config::Experiment& experiment,
                                          plugin::PluginHost& host, const PairList& pairs,
                                          const std::shared_ptr<spdlog::logger>& logger);

// The static checks above (no plugin is created).
ORFIELD_API std::vector<config::ValidationIssue> checkReferencedFiles(
    const config::Experiment& experiment, plugin::PluginHost& host);

// The driver created and configured, and its first frame read (with the OSM route).
ORFIELD_API std::vector<config::ValidationIssue> checkDriver(
    const config::Experiment& experiment, plugin::PluginHost& host,
    const std::shared_ptr<spdlog::logger>& logger);

// All of it: the static checks, then the driver and the pairs' plugins (those whose ids the
// static checks did not already fault). Empty = `orfield ablate` starts.
ORFIELD_API std::vector<config::ValidationIssue> checkExperiment(
    const config::Experiment& experiment, plugin::PluginHost& host,
    const std::shared_ptr<spdlog::logger>& logger);

}  // namespace orfield::pipeline
