#include "orfield/pipeline/dry_run.hpp"

#include <chrono>
#include <sstream>

#include "orfield/io/atomic_file.hpp"

namespace orfield::pipeline {

core::Expected<DryRunSummary> dryRun(const config::Experiment& experiment, plugin::PluginHost& host,
                                     const std::filesystem::path& run_dir,
                                     const std::shared_ptr<spdlog::logger>& logger) {
  ORFIELD_RETURN_IF_ERROR(
      io::writeFileAtomic(run_dir / "config.yaml", config::effectiveConfigText(experiment)));

  core::Observation observation;
  observation.geometry = core::GridGeometry::centred(0.16, 400, 400);
  const core::OrField straight = core::OrField::uniform(observation.geometry, {1.f, 0.f});

  DryRunSummary summary;
  std::ostringstream csv;
  csv << "kind,id,plugin,status,points,length_m,time_ms,message\n";
  auto quote = [](std::string s) {
    for (char& c : s) {
      if (c == '"' || c == '\n') c = '\'';
    }
    return "\"" + s + "\"";
  };

  for (const config::PluginSpec& spec : experiment.fields) {
    auto source = host.createFieldSource(spec.type, config::makeContext(experiment, spec, logger));
    core::Status status = source.status();
    const auto t0 = std::chrono::steady_clock::now();
    core::OrField field;
    if (source) status = source.value()->compute(observation, &field);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    ++summary.fields_run;
    if (!status.isOk()) ++summary.fields_failed;
    csv << "field," << spec.id << "," << spec.type << "," << (status.isOk() ? "ok" : "failed")
        << ",,," << ms << "," << quote(status.isOk() ? "" : status.toString()) << "\n";
    if (!status.isOk()) logger->warn("field {} ({}): {}", spec.id, spec.type, status.toString());
  }

  for (const config::PluginSpec& spec : experiment.planners) {
    auto planner = host.createPlanner(spec.type, config::makeContext(experiment, spec, logger));
    core::Status status = planner.status();
    plugin::PlanResult result;
    if (planner) {
      plugin::PlanRequest request;
      request.observation = &observation;
      request.field = &straight;
      request.seed = experiment.seed;
      status = planner.value()->plan(request, &result);
    }
    ++summary.planners_run;
    if (!status.isOk()) ++summary.planners_failed;
    csv << "planner," << spec.id << "," << spec.type << ","
        << (status.isOk() ? std::string(plugin::planStatusName(result.debug.status)) : "failed")
        << "," << result.path.size() << "," << result.path.lengthM() << "," << result.debug.time_ms
        << "," << quote(status.isOk() ? result.debug.note : status.toString()) << "\n";
    if (status.isOk()) {
      logger->info("planner {} ({}): {} points, {:.2f} m, {:.3f} ms", spec.id, spec.type,
                   result.path.size(), result.path.lengthM(), result.debug.time_ms);
    } else {
      logger->warn("planner {} ({}): {}", spec.id, spec.type, status.toString());
    }
  }
  ORFIELD_RETURN_IF_ERROR(io::writeFileAtomic(run_dir / "results.csv", csv.str()));

  std::ostringstream md;
  md << "# " << experiment.name << " (dry run)\n\n"
     << "Every plugin of `" << experiment.file.string()
     << "` created and run once on a synthetic frame (empty scan, straight-ahead field, 400 x 400 "
        "cells at 0.16 m).\n\n"
     << "| | run | failed |\n|---|---|---|\n"
     << "| field sources | " << summary.fields_run << " | " << summary.fields_failed << " |\n"
     << "| planners | " << summary.planners_run << " | " << summary.planners_failed << " |\n\n"
     << "Per plugin: `results.csv`. Effective configuration: `config.yaml`.\n";
  ORFIELD_RETURN_IF_ERROR(io::writeFileAtomic(run_dir / "summary.md", md.str()));
  return summary;
}

}  // namespace orfield::pipeline
