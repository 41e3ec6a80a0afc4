// `orfield run`: a dry run of an experiment (the driver created and its first frame read, every
// plugin of the pairs created, each pair run once on a synthetic frame) into a run folder.
#include <iostream>

#include "command.hpp"
#include "orfield/config/experiment.hpp"
#include "orfield/pipeline/records/run_folder.hpp"
#include "orfield/pipeline/tools/dry_run.hpp"

namespace orfield::cli {
namespace {

void setup(CLI::App& app, GlobalOptions& options) {
  auto* run =
      app.add_subcommand("run", "Dry-run an experiment: create every plugin, plan each pair once");
  auto file = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>("runs");
  run->add_option("CONFIG", *file, "Experiment YAML")->required();
  run->add_option("--out", *out, "Base folder; the run goes to <out>/<time>_<name>/")
      ->capture_default_str();
  run->footer(
      "Examples:\n"
      "  orfield run configs/ablation/demo.yaml\n"
      "  orfield run configs/ablation/demo.yaml --out /tmp/runs\n"
      "Creates the driver (reads its first frame) and every plugin of the pairs, computes each\n"
      "field and plans each pair once on a synthetic straight road. Writes config.yaml,\n"
      "results.csv and summary.md; <out>/latest points at the run. Exit 1 when anything failed.");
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
    if (summary->failures() == 0) return;
    std::cerr << *file << ": the dry run failed (" << summary->failures() << " problem(s)):\n";
    for (const std::string& p : summary->problems) std::cerr << "  " << p << "\n";
    throw Exit{1};
  });
}

}  // namespace
ORFIELD_CLI_COMMAND("run", setup);
}  // namespace orfield::cli
