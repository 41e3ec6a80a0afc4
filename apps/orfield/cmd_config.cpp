// `orfield config validate|print`: check a config as what it is (an experiment against the
// plugins' schemas and what its run will need, a sim or training config as one), or print an
// experiment's effective form (defaults merged).
#include <iostream>

#include "command.hpp"
#include "orfield/config/config_kind.hpp"
#include "orfield/config/experiment.hpp"
#include "orfield/config/yaml_util.hpp"
#include "orfield/learn/trainer.hpp"
#include "orfield/pipeline/tools/experiment_check.hpp"
#include "orfield/sim/sim_config.hpp"

namespace orfield::cli {
namespace {

struct ValidateArgs {
  std::string file;
  bool schema_only = false;
};

// A sim or training config: validated by its own loader, and the command that takes it named.
void validateOther(config::ConfigKind kind, const std::string& file) {
  core::Status status = kind == config::ConfigKind::kSim
                            ? sim::loadSimConfig(file).status()
                            : learn::TrainConfig::fromFile(file).status();
  const std::string what = std::string("a ") + config::configKindName(kind) +
                           ", not an experiment; " + config::commandFor(kind, file) + " takes it";
  if (!status.isOk()) {
    std::cerr << file << ": " << what << "; it has problems:\n  " << status.message() << "\n";
    throw Exit{1};
  }
  std::cout << file << ": OK (" << what << ")\n";
}

void validate(const ValidateArgs& args, GlobalOptions& options) {
  auto doc = config::loadYamlFile(args.file);
  if (!doc) {
    std::cerr << doc.status().message() << "\n";
    throw Exit{1};
  }
  const config::ConfigKind kind = config::configKindOf(*doc);
  if (kind != config::ConfigKind::kExperiment) return validateOther(kind, args.file);
  auto logger = makeCliLogger(options);
  auto host = makeHost(options, logger);
  auto experiment = config::loadExperiment(args.file, *host);
  if (!experiment) {
    std::cerr << experiment.status().message() << "\n";
    throw Exit{1};
  }
  auto issues = args.schema_only ? pipeline::checkReferencedFiles(*experiment, *host)
                                 : pipeline::checkExperiment(*experiment, *host, logger);
  if (!issues.empty()) {
    std::cerr << config::issuesToStatus(issues).withContext(args.file).message() << "\n";
    throw Exit{1};
  }
  const auto& e = *experiment;
  std::cout << args.file << ": OK (" << e.fields.size() << " field source(s), " << e.planners.size()
            << " planner(s), " << e.ablation.size() << " ablation pair(s)"
            << (e.driver ? ", driver " + e.driver->type
                         : ", no driver: `orfield run` dry-runs it, "
                           "ablate needs a driver: block")
            << (args.schema_only ? "; schema and files only, no plugin created" : "") << ")\n";
}

void setup(CLI::App& app, GlobalOptions& options) {
  auto* config = app.add_subcommand("config", "Validate or print an experiment config");
  config->require_subcommand(1);
  config->footer(
      "Examples:\n"
      "  orfield config validate configs/ablation/demo.yaml\n"
      "  orfield config print configs/ablation/demo.yaml > effective.yaml\n"
      "See `orfield config validate --help` and `orfield config print --help`.");
  auto file = std::make_shared<std::string>();
  auto args = std::make_shared<ValidateArgs>();

  auto* validate_cmd = config->add_subcommand(
      "validate", "Check a config and what its run needs; exit 1 with every problem listed");
  validate_cmd->add_option("FILE", args->file, "Experiment, sim or training YAML")->required();
  validate_cmd->add_flag("--schema-only", args->schema_only,
                         "Check the schema and the files named only; create no plugin");
  validate_cmd->footer(
      "Examples:\n"
      "  orfield config validate configs/ablation/demo.yaml\n"
      "  orfield config validate configs/sim/european.yaml\n"
      "  for f in configs/ablation/*.yaml; do orfield config validate $f || exit 1; done\n"
      "An experiment passes when `orfield ablate` will start on it: its schema, the files and\n"
      "folders it names, wrapper ids (source:, base:), the driver created and its first frame\n"
      "read, every plugin of the pairs created and configured. Each problem is printed as\n"
      "file:line:col: key.path: message. Exit 0 OK, 1 problems, 2 bad command line.");
  validate_cmd->callback([&options, args] { validate(*args, options); });

  auto* print = config->add_subcommand("print", "Print the effective config (defaults merged)");
  print->add_option("FILE", *file, "Experiment YAML")->required();
  print->footer(
      "Examples:\n"
      "  orfield config print configs/ablation/demo.yaml\n"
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
