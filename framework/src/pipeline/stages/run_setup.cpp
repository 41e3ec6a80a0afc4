#include "orfield/pipeline/stages/run_setup.hpp"

namespace orfield::pipeline {

core::Expected<RunSetup> RunSetup::create(const config::Experiment& experiment,
                                          plugin::PluginHost& host,
                                          const std::vector<std::string>& only,
                                          const std::shared_ptr<spdlog::logger>& logger,
                                          const AdjustObservation& adjust) {
  auto settings = EvaluationSettings::fromYaml(experiment.evaluation);
  if (!settings) return settings.status().withContext(experiment.file.string());
  auto observation = observe::ObserverParams::fromYaml(experiment.observation);
  if (!observation) return observation.status().withContext(experiment.file.string());
  if (adjust) ORFIELD_RETURN_IF_ERROR(adjust(&observation.value()));
  auto pairs = selectPairs(experiment, only);
  if (!pairs) return pairs.status();
  auto plugins = PluginSet::create(experiment, host, pairs.value(), logger);
  if (!plugins) return plugins.status();
  return RunSetup{std::move(settings.value()), std::move(observation.value()), pairs.value(),
                  usedFieldIds(pairs.value()), std::move(plugins.value())};
}

std::string RunSetup::methodName(std::size_t i) const {
  return config::Experiment::methodName(pairs.at(i).first, pairs.at(i).second);
}

}  // namespace orfield::pipeline
