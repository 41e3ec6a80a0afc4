// orfield: the command-line front end. Subcommands live in cmd_*.cpp and register themselves.
// Exit codes (also in --help): 0 success; 1 an error the command reported (its message on
// stderr); 3 out of memory (std::bad_alloc: the input is too large for this machine); 4 an
// unexpected exception (a bug: its what() on stderr); 2 a bad command line (CLI11's errors
// and an unknown subcommand, command.hpp). No exception leaves main(), so nothing ends in
// std::terminate's abort (only a shared library's own start-up, before main(), can still abort).
#include <algorithm>
#include <exception>
#include <iostream>
#include <new>

#include "command.hpp"
#include "orfield/core/allocator.hpp"
#include "orfield/version.hpp"

// jemalloc (linked when found, apps/orfield/CMakeLists.txt) reads this at start-up: keep freed
// pages instead of returning them after 10 s (its default). With the default, LibTorch's
// per-call buffers fault in again every training step: 8 samples/s instead of 32 for the lean
// network (docs/deep-field.md). glibc ignores the symbol and gets configureAllocator() instead.
extern "C" {
[[gnu::visibility("default")]] const char* malloc_conf = "dirty_decay_ms:-1,muzzy_decay_ms:-1";
}

namespace {

constexpr int kExitOutOfMemory = 3;
constexpr int kExitUnexpected = 4;

}  // namespace

int main(int argc, char** argv) {
  orfield::core::configureAllocator();  // per-frame grids: no page faults for every new one
  CLI::App app{
      "orfield: OSM-guided local planning with learned orientation fields.\n"
      "Plugins (field sources, planners, drivers) are loaded from shared libraries and "
      "combined by YAML experiment configs."};
  app.footer(
      "Examples:\n"
      "  orfield --version\n"
      "  orfield plugins list\n"
      "  orfield plugins info field_bezier\n"
      "  orfield plugins check field_bezier\n"
      "  orfield config validate configs/ablation/demo.yaml\n"
      "  orfield run configs/ablation/demo.yaml --out runs\n"
      "(configs/ paths are those of an orfield source checkout.)\n"
      "Exit codes: 0 success, 1 error (message on stderr), 3 out of memory, 4 unexpected "
      "exception (a bug), 2 bad command line.\n"
      "Docs: docs/config.md, docs/writing-a-plugin.md, docs/architecture.md");
  app.set_version_flag("--version", std::string("orfield ") + ORFIELD_VERSION_STRING +
                                        " (plugin ABI " + std::to_string(ORFIELD_ABI_MAJOR) + "." +
                                        std::to_string(ORFIELD_ABI_MINOR) + ")");
  app.require_subcommand(1);
  app.fallthrough();  // global options may also follow the subcommand

  orfield::cli::GlobalOptions options;
  app.add_option("--log-level", options.log_level,
                 "trace, debug, info, warn, error, critical or off")
      ->capture_default_str();
  app.add_option("--plugin-path", options.plugin_paths,
                 "Extra plugin directory, searched after the defaults (repeatable)");

  auto& registry = orfield::cli::commandRegistry();
  std::sort(registry.begin(), registry.end(),
            [](const auto& a, const auto& b) { return a.name < b.name; });
  for (auto& entry : registry) entry.setup(app, options);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return orfield::cli::exitOnParseError(app, e, argc, argv);  // usage errors: exit 2
  } catch (const orfield::cli::Exit& e) {
    return e.code;
  } catch (const std::bad_alloc& e) {
    std::cerr << "orfield: out of memory (" << e.what()
              << "): the input needs more memory than this machine has; use a smaller grid, "
                 "fewer frames or a smaller input\n";
    return kExitOutOfMemory;
  } catch (const std::exception& e) {
    std::cerr << "orfield: unexpected error (a bug, please report it): " << e.what() << "\n";
    return kExitUnexpected;
  } catch (...) {
    std::cerr << "orfield: unexpected error of an unknown type (a bug, please report it)\n";
    return kExitUnexpected;
  }
  return 0;
}
