// Benchmarks of the learned models: DeepOrField inference of the shipped model on the paper's
// 400 x 400 observation (1 and 2 threads), a whole demo frame with DOr./Bez (observation, learned
// field, Field-Bezier), the end-to-end baseline (En.: the shipped end_to_end model's inference
// and its planner call on the demo frame), and training throughput (samples/s, one thread) of
// the lean, the paper-size and the end-to-end network. deep_field_glibc_bench is the same program
// with glibc's malloc (tuned as the CLI tunes it) instead of jemalloc: the allocator comparison of
// docs/deep-field.md.
//   build/bench/bin/deep_field_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only
#include <benchmark/benchmark.h>

#include "orfield/config/yaml_util.hpp"
#include "orfield/learn/field_model.hpp"
#include "orfield/learn/shipped_model.hpp"
#include "orfield/learn/trainer.hpp"
#include "orfield/learn/trajectory_model.hpp"
#include "orfield/log/logging.hpp"
#include "orfield/observe/observer.hpp"
#include "orfield/plugin/plugin_host.hpp"

namespace {

namespace core = orfield::core;

orfield::plugin::PluginHost& host() {
  static orfield::plugin::PluginHost* h = [] {
    auto* x =
        new orfield::plugin::PluginHost(orfield::log::makeLogger("bench", spdlog::level::err));
    x->setSearchPaths({ORFIELD_PLUGIN_BUILD_DIR});
    (void)x->scan();
    return x;
  }();
  return *h;
}

orfield::plugin::PluginContext context(const std::string& type, const std::string& id,
                                       YAML::Node params) {
  orfield::plugin::PluginContext ctx;
  ctx.id = id;
  ctx.params = orfield::config::deepMerge(host().find(type).value()->schema->defaults(), params);
  ctx.config_dir = std::string(ORFIELD_SOURCE_DIR) + "/configs/ablation";
  ctx.logger = orfield::log::makeLogger(id, spdlog::level::err);
  return ctx;
}

// Frame 40 of the demo's simulated town (configs/sim/european.yaml, seed 7), observed as the demo
// observes it (labels free space, causal route).
struct DemoFrame {
  std::vector<std::shared_ptr<const core::Frame>> frames;
  DemoFrame() {
    YAML::Node p;
    p["config"] = "../sim/european.yaml";
    p["seed"] = 7;
    p["frames"] = 41;
    auto driver = host().createDriver("sim", context("sim", "sim", p));
    if (!driver) return;
    for (int i = 0; i <= 40; ++i) {
      auto f = std::make_shared<core::Frame>();
      if (!(*driver)->next(f.get()).isOk()) return;
      frames.push_back(f);
    }
  }
};

const DemoFrame& demoFrame() {
  static const DemoFrame d;
  return d;
}

core::Observation observe(orfield::observe::Observer& observer) {
  const auto& frames = demoFrame().frames;
  for (std::size_t i = 0; i + 1 < frames.size(); ++i) observer.remember(frames[i]);
  return *observer.observe(frames.back());
}

void deepInference(benchmark::State& state) {
  auto path = orfield::learn::shippedModelPath();
  if (!path) return state.SkipWithError(path.status().message().c_str());
  auto model = orfield::learn::FieldModel::load(*path);
  if (!model) return state.SkipWithError(model.status().message().c_str());
  orfield::observe::Observer observer({});
  const core::Observation obs = observe(observer);
  auto input = model->inputOf(obs);
  if (!input) return state.SkipWithError(input.status().message().c_str());
  for (auto _ : state) {
    auto delta = model->predictOffset(*input, static_cast<int>(state.range(0)));
    benchmark::DoNotOptimize(delta);
  }
}
BENCHMARK(deepInference)
    ->Name("deep/inference/400x400/threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// A demo frame as `orfield ablate` runs it for the pair DOr./Bez: observation, deep field (with
// the 15 x 15 filter), Field-Bezier.
void deepBezierFrame(benchmark::State& state) {
  if (demoFrame().frames.empty()) return state.SkipWithError("no demo frames");
  auto deep = host().createFieldSource("deep", context("deep", "DOr", {}));
  if (!deep) return state.SkipWithError(deep.status().message().c_str());
  auto bez = host().createPlanner("field_bezier", context("field_bezier", "Bez", {}));
  if (!bez) return state.SkipWithError(bez.status().message().c_str());
  const auto& frames = demoFrame().frames;
  for (auto _ : state) {
    state.PauseTiming();
    orfield::observe::Observer observer({});
    for (std::size_t i = 0; i + 1 < frames.size(); ++i) observer.remember(frames[i]);
    state.ResumeTiming();
    auto obs = observer.observe(frames.back());
    core::OrField field;
    const core::Status st = (*deep)->compute(*obs, &field);
    if (!st.isOk()) return state.SkipWithError(st.message().c_str());
    orfield::plugin::PlanRequest request;
    request.observation = &*obs;
    request.field = &field;
    orfield::plugin::PlanResult result;
    benchmark::DoNotOptimize((*bez)->plan(request, &result));
  }
}
BENCHMARK(deepBezierFrame)
    ->Name("deep/demo_frame/DOr_Bez")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The end-to-end baseline's network alone on the demo frame's input.
void endToEndInference(benchmark::State& state) {
  auto path = orfield::learn::shippedModelPath(orfield::learn::kShippedTrajectoryModelName);
  if (!path) return state.SkipWithError(path.status().message().c_str());
  auto model = orfield::learn::TrajectoryModel::load(*path);
  if (!model) return state.SkipWithError(model.status().message().c_str());
  orfield::observe::Observer observer({});
  const core::Observation obs = observe(observer);
  auto input = model->inputOf(obs);
  if (!input) return state.SkipWithError(input.status().message().c_str());
  for (auto _ : state) {
    auto w = model->predictWaypoints(*input, static_cast<int>(state.range(0)));
    benchmark::DoNotOptimize(w);
  }
}
BENCHMARK(endToEndInference)
    ->Name("end_to_end/inference/400x400/threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The end_to_end planner's call as `orfield ablate` makes it (input stacking and the network).
void endToEndPlan(benchmark::State& state) {
  if (demoFrame().frames.empty()) return state.SkipWithError("no demo frames");
  YAML::Node p;
  p["threads"] = static_cast<int>(state.range(0));
  auto planner = host().createPlanner("end_to_end", context("end_to_end", "En", p));
  if (!planner) return state.SkipWithError(planner.status().message().c_str());
  orfield::observe::Observer observer({});
  const core::Observation obs = observe(observer);
  orfield::plugin::PlanRequest request;
  request.observation = &obs;
  for (auto _ : state) {
    orfield::plugin::PlanResult result;
    benchmark::DoNotOptimize((*planner)->plan(request, &result));
  }
}
BENCHMARK(endToEndPlan)
    ->Name("end_to_end/plan/demo_frame/threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void training(benchmark::State& state, orfield::learn::NetworkSpec spec, int batch) {
  double samples_per_s = 0.0;
  for (auto _ : state) {
    samples_per_s = orfield::learn::measureTrainingThroughput(spec, 400, 400, batch, 2, 1);
  }
  state.counters["samples_per_s"] = samples_per_s;
}
BENCHMARK_CAPTURE(training, lean, orfield::learn::NetworkSpec::lean(), 8)
    ->Name("train/lean/batch8/threads:1")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3)
    ->UseRealTime();
BENCHMARK_CAPTURE(training, end_to_end, orfield::learn::NetworkSpec::trajectory(), 16)
    ->Name("train/end_to_end/batch16/threads:1")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3)
    ->UseRealTime();
BENCHMARK_CAPTURE(training, paper, orfield::learn::NetworkSpec::paper(), 2)
    ->Name("train/paper/batch2/threads:1")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
