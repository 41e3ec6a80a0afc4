// Dry run: creates every plugin of an experiment and plans once with every configured planner on a
// synthetic frame (an empty scan and a straight-ahead field on the default grid). It checks a
// configuration end to end and is what `orfield run` does until drivers and the ablation runner
// take over. Writes config.yaml, results.csv and summary.md into the run folder.
#pragma once

#include <spdlog/logger.h>

#include <filesystem>

#include "orfield/config/experiment.hpp"
#include "orfield/core/status.hpp"
#include "orfield/export.hpp"
#include "orfield/plugin/plugin_host.hpp"

namespace orfield::pipeline {

struct DryRunSummary {
  int planners_run = 0;
  int planners_failed = 0;
  int fields_run = 0;
  int fields_failed = 0;
};

ORFIELD_API core::Expected<DryRunSummary> dryRun(const config::Experiment& experiment,
                                                 plugin::PluginHost& host,
                                                 const std::filesystem::path& run_dir,
                                                 const std::shared_ptr<spdlog::logger>& logger);

}  // namespace orfield::pipeline
