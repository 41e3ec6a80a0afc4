// libFuzzer target: config::loadExperiment on an experiment YAML, the whole loader: top-level
// keys, plugin_paths, the plugin host's scan, every driver/field/planner block merged with its
// plugin's defaults and validated against its schema, the ablation list and the observation,
// evaluation and drive settings. The plugins are the schema-only libraries of the fuzz build
// (schema_only_plugin.cpp: each in-tree plugin's real schema). Any input must give an experiment
// or a Status error: never a crash, a sanitizer report, a leak or a hang.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>

#include "fuzz_input.hpp"
#include "orfield/config/experiment.hpp"
#include "orfield/log/logging.hpp"
#include "orfield/plugin/plugin_host.hpp"

namespace {

// The schema-only libraries, beside the fuzzer's bin/ folder: <build>/fuzz-plugins.
std::filesystem::path pluginDir() {
  return std::filesystem::canonical("/proc/self/exe").parent_path().parent_path() / "fuzz-plugins";
}

std::shared_ptr<spdlog::logger> quiet() {
  static const auto logger = orfield::log::makeLogger("fuzz", spdlog::level::off);
  return logger;
}

// A host that keeps every schema-only library loaded for the whole process, so that the scan of
// each input re-opens them cheaply instead of mapping them again.
const orfield::plugin::PluginHost& keeper() {
  static const auto host = [] {
    auto h = std::make_unique<orfield::plugin::PluginHost>(quiet());
    h->setSearchPaths({pluginDir()});
    (void)h->scan();
    return h;
  }();
  return *host;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  if (keeper().plugins().empty()) {
    std::fprintf(stderr, "fuzz_experiment: no schema-only plugin in %s\n", pluginDir().c_str());
    std::abort();
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace orfield;
  plugin::PluginHost host(quiet());
  host.setSearchPaths({pluginDir()});  // the input's plugin_paths are added by the loader
  const auto file = fuzz::writeInput("experiment.yaml", fuzz::asBytes(data, size));
  (void)config::loadExperiment(file, host);
  return 0;
}
