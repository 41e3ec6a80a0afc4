// Simulator hot paths, one core: a 500 m x 500 m town built (target <= 2 s) and one HDL-64E scan
// ray-cast with Embree (target <= 30 ms); Livox Mid-360 for comparison.
#include <benchmark/benchmark.h>

#include "orfield/sim/ego.hpp"
#include "orfield/sim/lidar.hpp"

namespace {

using namespace orfield::sim;

TownParams townParams(double size_m) {
  TownParams p;
  p.size_m = size_m;
  return p;
}

void buildTown500(benchmark::State& state) {
  for (auto _ : state) {
    auto town = buildTown(townParams(500), 1);
    if (!town) state.SkipWithError(town.status().message().c_str());
    benchmark::DoNotOptimize(town);
  }
}
BENCHMARK(buildTown500)->Name("sim_buildTown/500m")->Unit(benchmark::kMillisecond)->Iterations(3);

void scan(benchmark::State& state, const char* model) {
  static const Town town = buildTown(townParams(500), 1).value();
  static const EgoRoute route = planEgoRoute(town, EgoParams{}, 1).value();
  LidarParams lp;
  lp.model = model;
  auto sim = LidarSimulator::create(town, lp);
  if (!sim) {
    state.SkipWithError(sim.status().message().c_str());
    return;
  }
  std::size_t i = 0, points = 0;
  for (auto _ : state) {
    const auto pose =
        sensorPose(town, route.poses[(i * 7) % route.poses.size()], lp.mount_height_m);
    auto cloud = (*sim)->scan(pose, i++);
    points += cloud.size();
    benchmark::DoNotOptimize(cloud);
  }
  state.counters["points"] = static_cast<double>(points) / static_cast<double>(state.iterations());
}
BENCHMARK_CAPTURE(scan, hdl64e, "hdl64e")->Name("sim_scan/hdl64e")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(scan, livox, "livox_mid360")
    ->Name("sim_scan/livox_mid360")
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
