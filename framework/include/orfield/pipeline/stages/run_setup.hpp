// RunSetup: the first stage of every runner (ablate, robustness, drive). From an experiment it
// reads the `evaluation:` and `observation:` settings, selects the (field, planner) pairs that
// `--only` keeps, creates their plugin instances once, and lists the fields those pairs use (each
// is computed once per frame and shared by every planner on it).
#pragma once

#include <spdlog/logger.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "orfield/config/experiment.hpp"
#include "orfield/core/expected.hpp"
#include "orfield/export.hpp"
#include "orfield/observe/observer.hpp"
#include "orfield/pipeline/settings/evaluation_settings.hpp"
#include "orfield/pipeline/settings/selection.hpp"
#include "orfield/pipeline/stages/plugin_set.hpp"
#include "orfield/plugin/plugin_host.hpp"

namespace orfield::pipeline {

struct ORFIELD_API RunSetup {
  EvaluationSettings settings;
  observe::ObserverParams observation;
  Pairs pairs;
  std::vector<std::string> field_ids;  // usedFieldIds(pairs)
  PluginSet plugins;

  // A runner that needs other observation settings than the experiment's changes them in
  // `adjust` (called after they are read and before any plugin is created; an error stops).
  using AdjustObservation = std::function<core::Status(observe::ObserverParams*)>;
  static core::Expected<RunSetup> create(const config::Experiment& experiment,
                                         plugin::PluginHost& host,
                                         const std::vector<std::string>& only,
                                         const std::shared_ptr<spdlog::logger>& logger,
                                         const AdjustObservation& adjust = nullptr);

  // The method name of pair `i` ("field/planner", or the planner id for `none`).
  std::string methodName(std::size_t i) const;
};

}  // namespace orfield::pipeline
