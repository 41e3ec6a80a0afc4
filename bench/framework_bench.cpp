// Framework hot paths: plugin discovery and creation, config loading, grid conversions and field
// sampling. Benchmark names start with the framework function they time.
#include <benchmark/benchmark.h>

#include <random>

#include "orfield/config/experiment.hpp"
#include "orfield/core/or_field.hpp"
#include "orfield/log/logging.hpp"
#include "orfield/plugin/plugin_host.hpp"

namespace {

using namespace orfield;

std::shared_ptr<spdlog::logger> quiet() { return log::makeLogger("bench", spdlog::level::off); }

void PluginHost_scan(benchmark::State& state) {
  plugin::PluginHost host(quiet());
  host.setSearchPaths({ORFIELD_PLUGIN_BUILD_DIR});
  for (auto _ : state) {
    benchmark::DoNotOptimize(host.scan());
  }
  state.counters["plugins"] = static_cast<double>(host.plugins().size());
}
BENCHMARK(PluginHost_scan)->Unit(benchmark::kMillisecond);

void PluginHost_createPlanner_template(benchmark::State& state) {
  plugin::PluginHost host(quiet());
  host.setSearchPaths({ORFIELD_PLUGIN_BUILD_DIR});
  (void)host.scan();
  plugin::PluginContext ctx;
  ctx.logger = quiet();
  for (auto _ : state) {
    auto planner = host.createPlanner("template", ctx);
    benchmark::DoNotOptimize(planner);
  }
}
BENCHMARK(PluginHost_createPlanner_template)->Unit(benchmark::kMicrosecond);

void config_loadExperiment_template(benchmark::State& state) {
  plugin::PluginHost host(quiet());
  host.setSearchPaths({ORFIELD_PLUGIN_BUILD_DIR});
  const std::string file = std::string(ORFIELD_SOURCE_DIR) + "/configs/examples/template.yaml";
  for (auto _ : state) {
    auto e = config::loadExperiment(file, host);
    if (!e) state.SkipWithError(e.status().message().c_str());
    benchmark::DoNotOptimize(e);
  }
}
BENCHMARK(config_loadExperiment_template)->Unit(benchmark::kMillisecond);

void GridGeometry_cellOf(benchmark::State& state) {
  const core::GridGeometry g = core::GridGeometry::centred(0.16, 400, 400);
  std::mt19937 rng(0);
  std::uniform_real_distribution<double> u(-32.0, 32.0);
  std::vector<Eigen::Vector2d> pts(4096);
  for (auto& p : pts) p = {u(rng), u(rng)};
  for (auto _ : state) {
    long sum = 0;
    for (const auto& p : pts) {
      const core::CellIndex c = g.cellOf(p);
      sum += c.row + c.col;
    }
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(pts.size()));
}
BENCHMARK(GridGeometry_cellOf);

void OrField_sample(benchmark::State& state) {
  const core::GridGeometry g = core::GridGeometry::centred(0.16, 400, 400);
  core::OrField field = core::OrField::uniform(g, {1.f, 0.f});
  std::mt19937 rng(0);
  std::uniform_real_distribution<double> u(-32.0, 32.0);
  std::vector<Eigen::Vector2d> pts(4096);
  for (auto& p : pts) p = {u(rng), u(rng)};
  for (auto _ : state) {
    Eigen::Vector2f acc = Eigen::Vector2f::Zero();
    for (const auto& p : pts) acc += field.sample(p);
    benchmark::DoNotOptimize(acc);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(pts.size()));
}
BENCHMARK(OrField_sample);

}  // namespace

BENCHMARK_MAIN();
