// Hot paths of the observation pipeline and the classic field sources, one core: BEV of a
// 120k-point scan, initial field + distance map, the gradient field (2 EDTs + Dijkstra, through
// the plugin host) and geometric free space. Uses KITTI 00/000000.bin when ../shared/data has it,
// else a synthetic street scan of the same size.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>

#include "orfield/io/kitti_scan.hpp"
#include "orfield/log/logging.hpp"
#include "orfield/observe/bev_raster.hpp"
#include "orfield/observe/curve.hpp"
#include "orfield/observe/field_builders.hpp"
#include "orfield/observe/free_space.hpp"
#include "orfield/observe/initial_field.hpp"
#include "orfield/observe/training_labels.hpp"
#include "orfield/plugin/plugin_host.hpp"

namespace {

namespace fs = std::filesystem;
using namespace orfield;

core::PointCloud syntheticScan(std::size_t n) {
  core::PointCloud cloud;
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> ang(-M_PI, M_PI), rad(2.f, 45.f), u(0.f, 1.f);
  for (std::size_t i = 0; i < n; ++i) {
    const float a = ang(rng), r = rad(rng);
    const float x = r * std::cos(a), y = r * std::sin(a);
    const float z = std::abs(y) > 7.5f ? -1.73f + 3.f * u(rng) : -1.73f;
    cloud.points.push_back({x, y, z, u(rng)});
  }
  return cloud;
}

const core::PointCloud& scan() {
  static const core::PointCloud cloud = [] {
    const fs::path bin =
        fs::path(ORFIELD_SOURCE_DIR) / "../shared/data/kitti/sequences/00/velodyne/000000.bin";
    auto read = io::readVelodyneBin(bin);  // the project's reader (absent file: empty)
    core::PointCloud c = read ? std::move(read.value()) : core::PointCloud{};
    return c.points.size() > 1000 ? c : syntheticScan(120000);
  }();
  return cloud;
}

void BM_RasterizeBev(benchmark::State& state) {
  const observe::BevParams p;
  const core::PointCloud& cloud = scan();
  for (auto _ : state) benchmark::DoNotOptimize(observe::rasterizeBev(cloud, p));
  state.counters["points"] = static_cast<double>(cloud.size());
}
BENCHMARK(BM_RasterizeBev)->Name("rasterizeBev/400x400")->Unit(benchmark::kMillisecond);

void BM_InitialField(benchmark::State& state) {
  const auto g = core::GridGeometry::centred(0.16, 400, 400);
  core::Path route;
  for (double s = -32; s <= 32; s += 0.5) route.points.push_back({s, 8.0 * std::sin(s / 12.0)});
  observe::CurveParams cp;
  cp.kind =
      state.range(0) ? observe::CurveKind::kPiecewiseCubic : observe::CurveKind::kPaperQuadratic;
  for (auto _ : state) {
    auto curve = observe::fitCurve(route, cp);
    core::OrField f;
    core::Grid<float> d;
    observe::initialFieldFromCurve(*curve, g, {}, &f, &d);
    benchmark::DoNotOptimize(f.vectors().data());
  }
}
BENCHMARK(BM_InitialField)
    ->Name("initial/400x400/paper_quadratic")
    ->Arg(0)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_InitialField)
    ->Name("initial/400x400/piecewise_cubic")
    ->Arg(1)
    ->Unit(benchmark::kMillisecond);

void BM_GeometricFreeSpace(benchmark::State& state) {
  const observe::BevParams p;
  const core::PointCloud& cloud = scan();
  for (auto _ : state) benchmark::DoNotOptimize(observe::geometricFreeSpace(cloud, p, {}));
}
BENCHMARK(BM_GeometricFreeSpace)->Name("geometricFreeSpace/400x400")->Unit(benchmark::kMillisecond);

void BM_GradientPlugin(benchmark::State& state) {
  plugin::PluginHost host(log::makeLogger("bench", spdlog::level::warn));
  host.setSearchPaths({ORFIELD_PLUGIN_BUILD_DIR});
  (void)host.scan();
  auto info = host.find(state.range(0) ? "dijkstra" : "gradient");
  if (!info) {
    state.SkipWithError("plugin not built");
    return;
  }
  plugin::PluginContext ctx;
  ctx.params = info.value()->schema->defaults();
  ctx.logger = host.logger();
  auto src = host.createFieldSource(info.value()->type, ctx);
  if (!src) {
    state.SkipWithError(src.status().message().c_str());
    return;
  }
  core::Observation obs;
  obs.geometry = core::GridGeometry::centred(0.16, 400, 400);
  auto fs = observe::geometricFreeSpace(scan(), {}, {});
  obs.free_space = *fs;
  for (double s = -32; s <= 32; s += 0.5) obs.route_window.points.push_back({s, 0.0});
  core::OrField field;
  for (auto _ : state) {
    if (!src.value()->compute(obs, &field).isOk()) state.SkipWithError("compute failed");
    benchmark::DoNotOptimize(field.vectors().data());
  }
}
BENCHMARK(BM_GradientPlugin)->Name("gradient/400x400")->Arg(0)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GradientPlugin)->Name("dijkstra/400x400")->Arg(1)->Unit(benchmark::kMillisecond);

void BM_TrainingSample(benchmark::State& state) {
  const observe::BevParams p;
  const observe::BevGrid bev = observe::rasterizeBev(scan(), p);
  auto free = observe::geometricFreeSpace(scan(), p, {});
  observe::Mask blind(p.geometry, 0);
  for (std::size_t k = 0; k < blind.size(); ++k) {
    blind.data()[k] = (bev.data()[k][2] == 0.f && !free->data()[k]) ? 1 : 0;
  }
  observe::TrainingLabelParams labels;
  if (state.range(0) == 1) labels.field = observe::LabelField::kRouteTangent;
  std::mt19937_64 rng(1);
  std::size_t routes = 0, n = 0;
  for (auto _ : state) {
    auto s = observe::makeTrainingSample(bev, *free, blind, labels, &rng);
    routes += s->has_route;
    ++n;
  }
  state.counters["with_route"] = n ? static_cast<double>(routes) / static_cast<double>(n) : 0.0;
}
// Arg 0: the paper's gradient labels; 1: labels.field route_tangent (recipe v2).
BENCHMARK(BM_TrainingSample)
    ->Name("makeTrainingSample/400x400/gradient")
    ->Arg(0)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TrainingSample)
    ->Name("makeTrainingSample/400x400/route_tangent")
    ->Arg(1)
    ->Unit(benchmark::kMillisecond);

}  // namespace
BENCHMARK_MAIN();
