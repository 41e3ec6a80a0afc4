// `orfield config validate|print`: check an experiment against the plugins' schemas, or print its
// effective form (defaults merged).
#include <iostream>

#include "command.hpp"
#include "orfield/config/experiment.hpp"

namespace orfield::cli {
namespace {

void setup(CLI::App& app, GlobalOptions& options) {
  auto* config = app.add_subcommand("config", "Validate or print an experiment config");
  config->require_subcommand(1);
  config->footer(
      "Examples:\n"
      "  orfield config validate configs/ablation/demo.yaml\n"
      "  orfield config print configs/ablation/demo.yaml > effective.yaml\n"
      "See `orfield config validate --help` and `orfield config print --help`.");
  auto file = std::make_shared<std::string>();

  auto* validate =
      config->add_subcommand("validate", "Check a config; exit 1 with every problem listed");
  validate->add_option("FILE", *file, "Experiment YAML")->required();
  validate->footer(
      "Examples:\n"
      "  orfield config validate configs/examples/template.yaml\n"
      "  for f in configs/ablation/*.yaml; do orfield config validate $f || exit 1; done\n"
      "Each problem is printed as file:line:col: key.path: message.");
  validate->callback([&options, file] {
    auto host = makeHost(options, makeCliLogger(options));
    auto experiment = config::loadExperiment(*file, *host);
    if (!experiment) {
      std::cerr << experiment.status().message() << "\n";
      throw Exit{1};
    }
    std::cout << *file << ": OK (" << experiment->fields.size() << " field source(s), "
              << experiment->planners.size() << " planner(s), " << experiment->ablation.size()
              << " ablation pair(s)"
              << (experiment->driver ? ", driver " + experiment->driver->type : "") << ")\n";
  });

  auto* print = config->add_subcommand("print", "Print the effective config (defaults merged)");
  print->add_option("FILE", *file, "Experiment YAML")->required();
  print->footer(
      "Examples:\n"
      "  orfield config print configs/examples/template.yaml\n"
      "  orfield config print my.yaml > effective.yaml");
  print->callback([&options, file] {
    auto host = makeHost(options, makeCliLogger(options));
    auto experiment = config::loadExperiment(*file, *host);
    if (!experiment) {
      std::cerr << experiment.status().message() << "\n";
      throw Exit{1};
    }
    std::cout << config::effectiveConfigText(*experiment);
  });
}

}  // namespace
ORFIELD_CLI_COMMAND("config", setup);
}  // namespace orfield::cli
