#include "command.hpp"

#include <cstdio>
#include <iostream>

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
    throw Exit{2};
  }
  return log::makeLogger("orfield", level.value());
}

std::unique_ptr<plugin::PluginHost> makeHost(const GlobalOptions& options,
                                             std::shared_ptr<spdlog::logger> logger) {
  auto host = std::make_unique<plugin::PluginHost>(std::move(logger));
  for (const std::string& p : options.plugin_paths) host->addSearchPath(p);
  return host;
}

}  // namespace orfield::cli
