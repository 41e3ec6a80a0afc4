// Dry run (`orfield run`): checks an experiment end to end without its data stream. It runs the
// experiment checks (pipeline/tools/experiment_check.hpp: files the parameters name, the driver
// created and its first frame read, every plugin of the ablation pairs created as the runner
// creates them, wrappers reaching their base by id), then computes every used field once and plans
// once with every pair on a synthetic frame (pipeline/tools/synthetic_scene.hpp: a straight road
// with free space, the OSM route window, its curve, initial field and distance map, on the
// experiment's observation grid). Writes config.yaml, results.csv (one row per driver, field and
// pair) and summary.md into the run folder.
#pragma once

#include <spdlog/logger.h>

#include <filesystem>
#include <string>
#include <vector>

#include "orfield/config/experiment.hpp"
#include "orfield/core/status.hpp"
#include "orfield/export.hpp"
#include "orfield/plugin/plugin_host.hpp"

namespace orfield::pipeline {

struct DryRunSummary {
  int planners_run = 0;  // (field, planner) pairs planned
  int planners_failed = 0;
  int fields_run = 0;
  int fields_failed = 0;
  int setup_failed = 0;               // problems of the checks (driver, files, plugin creation)
  std::vector<std::string> problems;  // every failure, one line each ("key.path: message")
  int failures() const { return planners_failed + fields_failed + setup_failed; }
};

ORFIELD_API core::Expected<DryRunSummary> dryRun(const config::Experiment& experiment,
                                                 plugin::PluginHost& host,
                                                 const std::filesystem::path& run_dir,
                                                 const std::shared_ptr<spdlog::logger>& logger);

}  // namespace orfield::pipeline
