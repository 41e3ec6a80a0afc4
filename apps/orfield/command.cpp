#include "command.hpp"

#include <cstdio>
#include <iostream>
#include <optional>

#include "orfield/config/yaml_util.hpp"
#include "orfield/log/logging.hpp"

namespace orfield::cli {

std::vector<CommandEntry>& commandRegistry() {
  static std::vector<CommandEntry> registry;
  return registry;
}

bool registerCommand(std::string name, CommandSetup setup) {
  commandRegistry().push_back({std::move(name), std::move(setup)});
  return true;
}

std::shared_ptr<spdlog::logger> makeCliLogger(const GlobalOptions& options) {
  auto level = log::parseLevel(options.log_level);
  if (!level) {
    std::cerr << "orfield: --log-level: " << level.status().message() << "\n";
    throw Exit{kExitUsage};
  }
  return log::makeLogger("orfield", level.value());
}

namespace {

// Whether `token` is an option of `app` or of an app above it (global options fall through)
// that takes a value in the next argument.
bool takesSeparateValue(const CLI::App* app, const std::string& token) {
  if (token.find('=') != std::string::npos) return false;
  for (; app != nullptr; app = app->get_parent()) {
    if (const CLI::Option* opt = app->get_option_no_throw(token))
      return opt->get_items_expected_max() > 0;
  }
  return false;
}

struct UnknownCommand {
  const CLI::App* group;  // the app whose subcommand was misspelt
  std::string word;
};

// Walks argv down the subcommand tree: the first word where a group expects a subcommand and
// none matches, if any.
std::optional<UnknownCommand> findUnknownCommand(const CLI::App& app, int argc,
                                                 const char* const* argv) {
  const CLI::App* current = &app;
  for (int i = 1; i < argc; ++i) {
    const std::string token = argv[i];
    if (token.rfind("-", 0) == 0) {
      if (takesSeparateValue(current, token)) ++i;
      continue;
    }
    const auto subcommands = current->get_subcommands(std::function<bool(const CLI::App*)>());
    if (subcommands.empty()) return std::nullopt;  // a leaf command: the rest are its arguments
    const CLI::App* next = nullptr;
    for (const CLI::App* sub : subcommands) {
      if (sub->check_name(token)) next = sub;
    }
    if (next == nullptr) return UnknownCommand{current, token};
    current = next;
  }
  return std::nullopt;
}

std::string commandPath(const CLI::App* app) {
  std::string path;
  for (; app != nullptr; app = app->get_parent())
    path = app->get_parent() ? " " + app->get_name() + path : "orfield" + path;
  return path;
}

}  // namespace

int exitOnParseError(const CLI::App& app, const CLI::ParseError& error, int argc,
                     const char* const* argv) {
  if (error.get_exit_code() == 0) return app.exit(error);  // --help, --version
  if (auto unknown = findUnknownCommand(app, argc, argv)) {
    std::string best;
    std::size_t best_distance = 0;
    std::string known;
    for (const CLI::App* sub :
         unknown->group->get_subcommands(std::function<bool(const CLI::App*)>())) {
      const std::string& name = sub->get_name();
      known += (known.empty() ? "" : ", ") + name;
      const std::size_t d = config::editDistance(unknown->word, name);
      if (best.empty() || d < best_distance) best = name, best_distance = d;
    }
    const std::string group = commandPath(unknown->group);
    std::cerr << group << ": unknown command '" << unknown->word << "'";
    if (!best.empty() && best_distance <= std::max<std::size_t>(2, unknown->word.size() / 3))
      std::cerr << " (did you mean '" << best << "'?)";
    std::cerr << "; commands: " << known << ". See " << group << " --help\n";
    return kExitUsage;
  }
  (void)app.exit(error);  // CLI11's message (and its own code, 100 and up, not used)
  return kExitUsage;
}

std::unique_ptr<plugin::PluginHost> makeHost(const GlobalOptions& options,
                                             std::shared_ptr<spdlog::logger> logger) {
  auto host = std::make_unique<plugin::PluginHost>(std::move(logger));
  for (const std::string& p : options.plugin_paths) host->addSearchPath(p);
  return host;
}

}  // namespace orfield::cli
