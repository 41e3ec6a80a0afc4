// `orfield run`: a dry run of an experiment (every plugin created and run once on a synthetic
// frame) into a run folder.
#include <iostream>

#include "command.hpp"
#include "orfield/config/experiment.hpp"
#include "orfield/pipeline/dry_run.hpp"
#include "orfield/pipeline/run_folder.hpp"

namespace orfield::cli {
namespace {

void setup(CLI::App& app, GlobalOptions& options) {
  auto* run = app.add_subcommand("run", "Dry-run an experiment: create every plugin, plan once");
  auto file = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>("runs");
  run->add_option("CONFIG", *file, "Experiment YAML")->required();
  run->add_option("--out", *out, "Base folder; the run goes to <out>/<time>_<name>/")
      ->capture_default_str();
  run->footer(
      "Examples:\n"
      "  orfield run configs/examples/template.yaml\n"
      "  orfield run configs/examples/template.yaml --out /tmp/runs\n"
      "Writes config.yaml, results.csv and summary.md; <out>/latest points at the run.");
  run->callback([&options, file, out] {
    auto logger = makeCliLogger(options);
    auto host = makeHost(options, logger);
    auto experiment = config::loadExperiment(*file, *host);
    if (!experiment) {
      std::cerr << experiment.status().message() << "\n";
      throw Exit{1};
    }
    auto dir = pipeline::createRunFolder(*out, experiment->name);
    if (!dir) {
      std::cerr << dir.status().message() << "\n";
      throw Exit{1};
    }
    auto summary = pipeline::dryRun(*experiment, *host, *dir, logger);
    if (!summary) {
      std::cerr << summary.status().message() << "\n";
      throw Exit{1};
    }
    std::cout << "run folder: " << dir->string() << "\n";
    if (summary->planners_failed + summary->fields_failed > 0) throw Exit{1};
  });
}

}  // namespace
ORFIELD_CLI_COMMAND("run", setup);
}  // namespace orfield::cli
