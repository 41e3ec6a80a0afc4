// Free space on one core, 400 x 400 grid: the geometric free space (no labels) on the real KITTI
// 00/000000 scan (when ../shared/data has it) and on simulated HDL-64E frames of both sim towns,
// and the label free space on the same simulated frame for comparison. The sim benchmarks report
// the IoU of the geometric against the label free space as a counter.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>
#include <string>

#include "orfield/io/kitti_scan.hpp"
#include "orfield/observe/bev_raster.hpp"
#include "orfield/observe/free_space.hpp"
#include "orfield/sim/ego.hpp"
#include "orfield/sim/lidar.hpp"
#include "orfield/sim/sim_config.hpp"
#include "orfield/sim/town.hpp"

namespace {

namespace fs = std::filesystem;
using namespace orfield;

const core::PointCloud* kittiScan() {
  static const core::PointCloud cloud = [] {
    const fs::path bin =
        fs::path(ORFIELD_SOURCE_DIR) / "../shared/data/kitti/sequences/00/velodyne/000000.bin";
    auto read = io::readVelodyneBin(bin);  // the project's reader (absent file: empty)
    core::PointCloud c = read ? std::move(read.value()) : core::PointCloud{};
    return c;
  }();
  return cloud.points.size() > 1000 ? &cloud : nullptr;
}

// One labelled scan a third of the way along the ego route of configs/sim/<config>.yaml.
const core::PointCloud* simScan(const std::string& config) {
  static std::map<std::string, core::PointCloud> cache;
  auto it = cache.find(config);
  if (it != cache.end()) return it->second.empty() ? nullptr : &it->second;
  core::PointCloud& cloud = cache[config];
  auto cfg = sim::loadSimConfig(fs::path(ORFIELD_SOURCE_DIR) / "configs/sim" / (config + ".yaml"));
  if (!cfg) return nullptr;
  auto town = sim::buildTown(cfg->town, cfg->seed);
  if (!town) return nullptr;
  auto route = sim::planEgoRoute(*town, cfg->ego, cfg->seed);
  if (!route || route->poses.empty()) return nullptr;
  auto lidar = sim::LidarSimulator::create(*town, cfg->lidar);
  if (!lidar) return nullptr;
  const std::size_t i = route->poses.size() / 3;
  cloud = (*lidar)->scan(sim::sensorPose(*town, route->poses[i], cfg->lidar.mount_height_m), i);
  return cloud.empty() ? nullptr : &cloud;
}

void BM_GeometricKitti(benchmark::State& state) {
  const core::PointCloud* cloud = kittiScan();
  if (!cloud) {
    state.SkipWithError("KITTI 00/000000.bin absent");
    return;
  }
  const observe::BevParams bev;
  for (auto _ : state) benchmark::DoNotOptimize(observe::geometricFreeSpace(*cloud, bev, {}));
  state.counters["points"] = static_cast<double>(cloud->size());
}
BENCHMARK(BM_GeometricKitti)
    ->Name("geometricFreeSpace/400x400/kitti00")
    ->Unit(benchmark::kMillisecond);

void BM_GeometricSim(benchmark::State& state, const std::string& config) {
  const core::PointCloud* cloud = simScan(config);
  if (!cloud) {
    state.SkipWithError("simulated frame unavailable");
    return;
  }
  const observe::BevParams bev;
  for (auto _ : state) benchmark::DoNotOptimize(observe::geometricFreeSpace(*cloud, bev, {}));
  auto geo = observe::geometricFreeSpace(*cloud, bev, {});
  const observe::Mask truth =
      observe::freeSpaceFromLabels(observe::rasterizeLabels(*cloud, bev), {});
  state.counters["points"] = static_cast<double>(cloud->size());
  state.counters["iou"] = geo ? observe::maskIoU(*geo, truth) : 0.0;
}
BENCHMARK_CAPTURE(BM_GeometricSim, european, std::string("european"))
    ->Name("geometricFreeSpace/400x400/sim_european")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_GeometricSim, suburban, std::string("suburban"))
    ->Name("geometricFreeSpace/400x400/sim_suburban")
    ->Unit(benchmark::kMillisecond);

// The label free space (rasterised labels given) on the european frame: the reference cost.
void BM_LabelFreeSpace(benchmark::State& state) {
  const core::PointCloud* cloud = simScan("european");
  if (!cloud) {
    state.SkipWithError("simulated frame unavailable");
    return;
  }
  const observe::BevParams bev;
  const auto labels = observe::rasterizeLabels(*cloud, bev);
  for (auto _ : state) benchmark::DoNotOptimize(observe::freeSpaceFromLabels(labels, {}));
}
BENCHMARK(BM_LabelFreeSpace)
    ->Name("freeSpaceFromLabels/400x400/sim_european")
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
