// Subcommand registry of the CLI. Each cmd_*.cpp registers its own subcommand with
// ORFIELD_CLI_COMMAND, so adding a subcommand touches no other file.
#pragma once

#include <spdlog/logger.h>
#include <CLI/CLI.hpp>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "orfield/plugin/plugin_host.hpp"

namespace orfield::cli {

// Options shared by every subcommand.
struct GlobalOptions {
  std::string log_level = "info";
  std::vector<std::string> plugin_paths;  // --plugin-path, searched after the default paths
};

// The logger for this invocation at the requested level.
std::shared_ptr<spdlog::logger> makeCliLogger(const GlobalOptions& options);

// A plugin host on the default search path plus --plugin-path entries (not yet scanned).
std::unique_ptr<plugin::PluginHost> makeHost(const GlobalOptions& options,
                                             std::shared_ptr<spdlog::logger> logger);

// The CLI's exit codes, one set for every subcommand (README, "Exit codes"); main() maps
// every layer's failure onto them.
inline constexpr int kExitOk = 0;
inline constexpr int kExitError = 1;  // the command failed; the reason is on stderr
inline constexpr int kExitUsage = 2;  // bad command line: unknown command or option, bad value
inline constexpr int kExitInterrupted = 130;  // stopped by Ctrl-C (train: go on with --resume)

// Thrown by a subcommand to end the program with `code` after printing its own message.
struct Exit {
  int code;
};

// Prints a command-line error the way every subcommand does (an unknown subcommand is named with
// the closest known one) and returns the exit code: 0 for --help and --version, else kExitUsage.
int exitOnParseError(const CLI::App& app, const CLI::ParseError& error, int argc,
                     const char* const* argv);

using CommandSetup = std::function<void(CLI::App& app, GlobalOptions& options)>;

struct CommandEntry {
  std::string name;
  CommandSetup setup;
};

std::vector<CommandEntry>& commandRegistry();
bool registerCommand(std::string name, CommandSetup setup);

}  // namespace orfield::cli

#define ORFIELD_CLI_COMMAND(name, setup) \
  static const bool orfield_cli_registered_ = ::orfield::cli::registerCommand(name, setup)
