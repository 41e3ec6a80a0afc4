// The online loop's latency (issue 14 item 2's target: scan arrival to path publication <= 100 ms
// median with IOr./Bez and DOr./Bez, no dropped scans at 10 Hz): `orfield serve` on the sim
// driver in closed loop (configs/serve/sim.yaml, the small town's tour), 200 cycles per method.
// Each run reports the serve summary's figures as counters: median / p95 / max cycle ms (scan
// arrival to the end of the cycle's compute and command), late and stalled cycles (past the
// 100 ms deadline: at 10 Hz each one is a scan that arrived while serve was busy), stops.
//   build/bench/bin/serve_bench --benchmark_counters_tabular=true   (serve/sim/IOr_Bez, DOr_Bez)
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>

#include "orfield/config/experiment.hpp"
#include "orfield/log/logging.hpp"
#include "orfield/pipeline/runners/serve.hpp"
#include "orfield/plugin/plugin_host.hpp"

namespace {

namespace fs = std::filesystem;

void serveSim(benchmark::State& state, const std::string& method) {
  auto logger = orfield::log::makeLogger("bench", spdlog::level::err);
  orfield::plugin::PluginHost host(logger);
  host.setSearchPaths({ORFIELD_PLUGIN_BUILD_DIR});
  auto experiment = orfield::config::loadExperiment(
      fs::path(ORFIELD_SOURCE_DIR) / "configs/serve/sim.yaml", host);
  if (!experiment) {
    state.SkipWithError(experiment.status().toString().c_str());
    return;
  }
  orfield::pipeline::ServeSummary last;
  int run = 0;
  for (auto _ : state) {
    orfield::pipeline::ServeOptions options;
    options.method = method;
    options.loop.max_cycles = 200;
    options.out_dir =
        fs::temp_directory_path() /
        ("orfield_serve_bench_" + std::to_string(::getpid()) + "_" + std::to_string(run++));
    fs::remove_all(options.out_dir);
    fs::create_directories(options.out_dir);
    auto summary = orfield::pipeline::runServe(*experiment, host, options, logger);
    fs::remove_all(options.out_dir);
    if (!summary) {
      state.SkipWithError(summary.status().toString().c_str());
      return;
    }
    last = summary.value();
  }
  state.counters["median_ms"] = last.median_ms;
  state.counters["p95_ms"] = last.p95_ms;
  state.counters["max_ms"] = last.max_ms;
  state.counters["frames"] = static_cast<double>(last.frames);
  state.counters["late"] = static_cast<double>(last.late + last.stalled);
  state.counters["failed"] = static_cast<double>(last.failed);
  state.counters["stops"] = static_cast<double>(last.stops);
  state.counters["dropped"] = static_cast<double>(last.dropped);
}

// Names as the other benchmarks: the framework function first.
const bool kRegistered = [] {
  for (const char* method : {"IOr/Bez", "DOr/Bez"}) {
    std::string name = std::string("serve/sim/") + method;
    name[name.find('/', 10)] = '_';
    benchmark::RegisterBenchmark(name.c_str(), serveSim, std::string(method))
        ->Unit(benchmark::kMillisecond)
        ->Iterations(1)
        ->UseRealTime();
  }
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
