#include "orfield/pipeline/tools/dry_run.hpp"

#include <algorithm>
#include <sstream>

#include "orfield/io/atomic_file.hpp"
#include "orfield/observe/observer.hpp"
#include "orfield/pipeline/settings/evaluation_settings.hpp"
#include "orfield/pipeline/stages/frame_stages.hpp"
#include "orfield/pipeline/tools/experiment_check.hpp"
#include "orfield/pipeline/tools/synthetic_scene.hpp"

namespace orfield::pipeline {
namespace {

std::string quote(std::string s) {
  for (char& c : s) {
    if (c == '"' || c == '\n') c = '\'';
  }
  return "\"" + s + "\"";
}

// results.csv and the summary's counts, row by row.
struct DryRunTable {
  std::ostringstream csv;
  DryRunSummary summary;

  DryRunTable() { csv << "kind,id,plugin,status,points,length_m,time_ms,message\n"; }
  void setupProblem(const config::ValidationIssue& issue) {
    ++summary.setup_failed;
    summary.problems.push_back(issue.toString());
    csv << "check," << issue.key_path << ",,failed,,,," << quote(issue.toString()) << "\n";
  }
  void field(const config::PluginSpec& spec, const FieldResult& r) {
    ++summary.fields_run;
    if (!r.status.isOk()) {
      ++summary.fields_failed;
      summary.problems.push_back("fields." + spec.id + ": " + r.status.toString());
    }
    csv << "field," << spec.id << "," << spec.type << "," << (r.status.isOk() ? "ok" : "failed")
        << ",,," << r.ms << "," << quote(r.status.isOk() ? "" : r.status.toString()) << "\n";
  }
  void pair(const std::string& method, const config::PluginSpec& spec, const PlanOutcome& o) {
    ++summary.planners_run;
    const bool ok = o.status.isOk();
    if (!ok) {
      ++summary.planners_failed;
      summary.problems.push_back(method + ": " + o.status.toString());
    }
    csv << "planner," << method << "," << spec.type << ","
        << (ok ? std::string(plugin::planStatusName(o.result.debug.status)) : "failed") << ","
        << o.result.path.size() << "," << o.result.path.lengthM() << "," << o.ms << ","
        << quote(ok ? o.result.debug.note : o.status.toString()) << "\n";
  }
};

core::GridGeometry observationGrid(const config::Experiment& experiment) {
  auto params = observe::ObserverParams::fromYaml(experiment.observation);
  return params ? params->bev.geometry : core::GridGeometry::centred(0.16, 400, 400);
}

double timeBudgetMs(const config::Experiment& experiment) {
  auto settings = EvaluationSettings::fromYaml(experiment.evaluation);
  return settings ? settings->time_budget_ms : EvaluationSettings{}.time_budget_ms;
}

// The ablation pairs, then each planner no pair uses (field-free: it plans on the straight-ahead
// initial field), then each unused field with the first planner (computed, not planned).
PairList dryRunPairs(const config::Experiment& e) {
  PairList pairs = e.ablation;
  auto used = [&](const std::string& id, bool field) {
    return std::any_of(e.ablation.begin(), e.ablation.end(),
                       [&](const auto& p) { return (field ? p.first : p.second) == id; });
  };
  for (const config::PluginSpec& p : e.planners) {
    if (!used(p.id, false)) pairs.emplace_back("none", p.id);
  }
  for (const config::PluginSpec& f : e.fields) {
    if (!used(f.id, true) && !e.planners.empty()) pairs.emplace_back(f.id, e.planners[0].id);
  }
  return pairs;
}

PlanOutcome planPair(const config::Experiment& experiment, const PluginSet& plugins,
                     const std::pair<std::string, std::string>& pair,
                     const core::Observation& observation, const FrameFields& fields,
                     bool in_ablation) {
  const FieldResult* field = fieldOf(fields, pair.first);
  if (field && !field->status.isOk()) {
    PlanOutcome skipped;
    skipped.status = core::failedPrecondition("not planned: field " + pair.first + " failed");
    return skipped;
  }
  const core::OrField* input = field ? &field->field : nullptr;
  if (!in_ablation) input = &*observation.initial_field;
  return planOn(*plugins.planner(pair.second), observation, input, timeBudgetMs(experiment),
                experiment.seed);
}

void planEveryPair(const config::Experiment& experiment, const PluginSet& plugins,
                   const PairList& pairs, DryRunTable* table, spdlog::logger& logger) {
  const core::Observation observation = straightRoadObservation(observationGrid(experiment));
  const std::vector<std::string> ids = usedFieldIds(pairs);
  const FrameFields fields = computeFields(plugins, ids, observation, "dry run", logger);
  for (const std::string& id : ids) table->field(*experiment.findField(id), fields.at(id));
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const auto& [field_id, planner_id] = pairs[i];
    const bool in_ablation = i < experiment.ablation.size();
    if (!in_ablation && field_id != "none") continue;  // an unused field: computed only
    const std::string method =
        in_ablation ? config::Experiment::methodName(field_id, planner_id) : planner_id;
    const PlanOutcome outcome =
        planPair(experiment, plugins, pairs[i], observation, fields, in_ablation);
    table->pair(method, *experiment.findPlanner(planner_id), outcome);
    if (outcome.status.isOk()) {
      logger.info("{}: {} points, {:.2f} m, {:.3f} ms", method, outcome.result.path.size(),
                  outcome.result.path.lengthM(), outcome.ms);
    } else {
      logger.warn("{}: {}", method, outcome.status.toString());
    }
  }
}

std::string summaryText(const config::Experiment& experiment, const DryRunSummary& s) {
  std::ostringstream md;
  md << "# " << experiment.name << " (dry run)\n\n"
     << "Every plugin of `" << experiment.file.string()
     << "` created as the runner creates it (the driver's first frame read), every used field "
        "computed and every pair planned once on a synthetic straight road (free space, OSM "
        "route window, curve, initial field and distance map on the observation grid).\n\n"
     << "| | run | failed |\n|---|---|---|\n"
     << "| checks (driver, files, plugin creation) | | " << s.setup_failed << " |\n"
     << "| field sources | " << s.fields_run << " | " << s.fields_failed << " |\n"
     << "| pairs planned | " << s.planners_run << " | " << s.planners_failed << " |\n\n";
  for (const std::string& p : s.problems) md << "* " << p << "\n";
  md << "\nPer plugin: `results.csv`. Effective configuration: `config.yaml`.\n";
  return md.str();
}

}  // namespace

core::Expected<DryRunSummary> dryRun(const config::Experiment& experiment, plugin::PluginHost& host,
                                     const std::filesystem::path& run_dir,
                                     const std::shared_ptr<spdlog::logger>& logger) {
  ORFIELD_RETURN_IF_ERROR(
      io::writeFileAtomic(run_dir / "config.yaml", config::effectiveConfigText(experiment)));
  DryRunTable table;
  std::vector<config::ValidationIssue> setup = checkReferencedFiles(experiment, host);
  if (setup.empty()) setup = checkDriver(experiment, host, logger);
  const PairList pairs = dryRunPairs(experiment);
  PairPlugins created = createPairPlugins(experiment, host, pairs, logger);
  setup.insert(setup.end(), created.issues.begin(), created.issues.end());
  for (const config::ValidationIssue& issue : setup) {
    table.setupProblem(issue);
    logger->warn("{}", issue.toString());
  }
  if (created.plugins) planEveryPair(experiment, *created.plugins, pairs, &table, *logger);
  ORFIELD_RETURN_IF_ERROR(io::writeFileAtomic(run_dir / "results.csv", table.csv.str()));
  ORFIELD_RETURN_IF_ERROR(
      io::writeFileAtomic(run_dir / "summary.md", summaryText(experiment, table.summary)));
  return table.summary;
}

}  // namespace orfield::pipeline
