// Planner benchmarks on the paper's layout (400 x 400 cells of 0.16 m) with a road turning left
// at a junction, 15 x 15 uniform filtered like the authors' evaluation. Each planner is loaded
// through the plugin host; the chosen path's field energy is reported next to the time.
//   build/bench/bin/planners_bench --benchmark_repetitions=10 --benchmark_report_aggregates_only
#include <benchmark/benchmark.h>

#include <any>
#include <array>
#include <map>
#include <memory>
#include <string>

#include "orfield/log/logging.hpp"
#include "orfield/plan/field_energy.hpp"
#include "orfield/plan/field_filters.hpp"
#include "orfield/plan/synthetic_fields.hpp"
#include "orfield/plugin/plugin_host.hpp"

namespace {

using orfield::plugin::Planner;

struct Scene {
  orfield::core::GridGeometry geometry = orfield::core::GridGeometry::centred(0.16, 400, 400);
  orfield::core::OrField field;
  orfield::core::Observation observation;

  Scene() {
    field = *orfield::plan::uniformFilter(orfield::plan::leftTurnField(geometry), 15);
    observation.geometry = geometry;
    observation.free_space = orfield::plan::leftTurnFreeSpace(geometry);
    observation.route_window.points = {{0.0, 0.0}, {8.0, 0.0}, {12.0, 4.0}, {12.0, 16.0}};
  }
};

const Scene& scene() {
  static const Scene s;
  return s;
}

orfield::plugin::PluginHost& host() {
  // Never destroyed: planners created from it may outlive static destruction order.
  static orfield::plugin::PluginHost* h = [] {
    auto* x =
        new orfield::plugin::PluginHost(orfield::log::makeLogger("bench", spdlog::level::err));
    x->setSearchPaths({ORFIELD_PLUGIN_BUILD_DIR});
    (void)x->scan();
    return x;
  }();
  return *h;
}

std::shared_ptr<Planner> makePlanner(const std::string& type, const YAML::Node& params,
                                     const std::string& id);

// Planner ids the ceres_smoothed wrapper may name as its base.
std::shared_ptr<Planner> basePlanner(const std::string& id) {
  if (id == "Bez") return makePlanner("field_bezier", {}, id);
  YAML::Node p;
  p["profile"] = "paper_kitti";
  if (id == "RRT") return makePlanner("field_rrt_star", p, id);
  return nullptr;
}

std::shared_ptr<Planner> makePlanner(const std::string& type, const YAML::Node& params,
                                     const std::string& id) {
  auto info = host().find(type);
  if (!info) return nullptr;
  YAML::Node merged = info.value()->schema->defaults();
  for (const auto& kv : params) merged[kv.first.as<std::string>()] = kv.second;
  orfield::plugin::PluginContext ctx;
  ctx.id = id;
  ctx.type = type;
  ctx.params = merged;
  ctx.logger = host().logger();
  ctx.planner = [](const std::string& base) -> orfield::core::Expected<std::shared_ptr<Planner>> {
    auto p = basePlanner(base);
    if (!p) return orfield::core::notFound("no planner '" + base + "' in the benchmark");
    return p;
  };
  auto planner = host().createPlanner(type, ctx);
  return planner ? planner.value() : nullptr;
}

void runPlanner(benchmark::State& state, const std::string& type, const YAML::Node& params) {
  auto planner = makePlanner(type, params, type);
  if (!planner) {
    state.SkipWithError(("plugin '" + type + "' not built in " ORFIELD_PLUGIN_BUILD_DIR).c_str());
    return;
  }
  orfield::plugin::PlanRequest request;
  request.field = &scene().field;
  request.observation = &scene().observation;
  request.time_budget_ms = 1000.0;  // large: the benchmark times the full algorithm
  request.seed = 1;
  orfield::plugin::PlanResult result;
  for (auto _ : state) {
    const auto status = planner->plan(request, &result);
    if (!status.isOk()) {
      state.SkipWithError(status.toString().c_str());
      return;
    }
    benchmark::DoNotOptimize(result.path.points.data());
  }
  state.counters["energy"] = result.debug.energy;
  state.counters["iterations"] = result.debug.iterations;
  state.counters["path_m"] = result.path.lengthM();
  state.counters["end_y_m"] = result.path.empty() ? 0.0 : result.path.points.back().y();
}

void fieldBezier(benchmark::State& state) { runPlanner(state, "field_bezier", {}); }
void fieldBezierNoDebug(benchmark::State& state) {
  YAML::Node p;
  p["record_candidates"] = false;
  runPlanner(state, "field_bezier", p);
}

void fieldRrtStar(benchmark::State& state, const char* profile) {
  YAML::Node p;
  p["profile"] = profile;
  runPlanner(state, "field_rrt_star", p);
}

void rrtStar(benchmark::State& state, const char* profile) {
  YAML::Node p;
  p["profile"] = profile;
  runPlanner(state, "rrt_star", p);
}

void ceresSmoothed(benchmark::State& state, const char* base) {
  YAML::Node p;
  p["base"] = base;
  runPlanner(state, "ceres_smoothed", p);
}

// The segmentation baseline (Se.) on one frame as a run sees it: the left-turn free space, a BEV
// observed within 25 m of the ego (blind beyond: frontiers where the road leaves the view, not
// only at the grid edge), the frame's time advancing 0.1 s per call and the runner's state slot,
// so the change term works on a full 2.1 s window.
void segmentation(benchmark::State& state) {
  auto planner = makePlanner("segmentation", {}, "Se");
  if (!planner) {
    state.SkipWithError("plugin 'segmentation' not built in " ORFIELD_PLUGIN_BUILD_DIR);
    return;
  }
  orfield::core::Observation obs = scene().observation;
  obs.bev = orfield::core::Grid<std::array<float, 3>>(obs.geometry, {0.f, 0.f, 0.f});
  for (int r = 0; r < obs.geometry.rows; ++r) {
    for (int c = 0; c < obs.geometry.cols; ++c) {
      if (obs.geometry.centreOf({r, c}).norm() < 25.0) obs.bev.at(r, c) = {0.3f, 0.4f, 0.5f};
    }
  }
  auto frame = std::make_shared<orfield::core::Frame>();
  std::any slot;
  orfield::plugin::PlanRequest request;
  request.observation = &obs;
  request.time_budget_ms = 1000.0;
  request.seed = 1;
  request.state = &slot;
  orfield::plugin::PlanResult result;
  for (auto _ : state) {
    frame->stamp_s += 0.1;
    obs.frame = frame;
    const auto status = planner->plan(request, &result);
    if (!status.isOk()) {
      state.SkipWithError(status.toString().c_str());
      return;
    }
    benchmark::DoNotOptimize(result.path.points.data());
  }
  state.counters["iterations"] = result.debug.iterations;
  state.counters["path_m"] = result.path.lengthM();
  state.counters["end_y_m"] = result.path.empty() ? 0.0 : result.path.points.back().y();
}

// Building the benchmark field: the 15 x 15 filter alone (a framework helper).
void uniformFilter15(benchmark::State& state) {
  const auto raw = orfield::plan::leftTurnField(scene().geometry);
  for (auto _ : state) {
    auto out = orfield::plan::uniformFilter(raw, 15);
    benchmark::DoNotOptimize(out->vectors().data());
  }
}

}  // namespace

BENCHMARK(fieldBezier)->Name("field_bezier/400x400")->Unit(benchmark::kMillisecond);
BENCHMARK(fieldBezierNoDebug)
    ->Name("field_bezier/400x400/no_candidates")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(fieldRrtStar, paper_kitti, "paper_kitti")
    ->Name("field_rrt_star/paper_kitti/400x400")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(fieldRrtStar, paper_campus, "paper_campus")
    ->Name("field_rrt_star/paper_campus/400x400")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(fieldRrtStar, authors_code, "authors_code")
    ->Name("field_rrt_star/authors_code/400x400")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(fieldRrtStar, authors_exact, "authors_exact")
    ->Name("field_rrt_star/authors_exact/400x400")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(rrtStar, authors_exact, "authors_exact")
    ->Name("rrt_star/authors_exact/400x400")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(rrtStar, ompl, "ompl")
    ->Name("rrt_star/ompl/400x400")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(ceresSmoothed, Bez, "Bez")
    ->Name("ceres_smoothed/Bez/400x400")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(ceresSmoothed, RRT, "RRT")
    ->Name("ceres_smoothed/RRT/400x400")
    ->Unit(benchmark::kMillisecond);
BENCHMARK(segmentation)->Name("segmentation/400x400")->Unit(benchmark::kMillisecond);
BENCHMARK(uniformFilter15)->Name("uniformFilter/15x15/400x400")->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
