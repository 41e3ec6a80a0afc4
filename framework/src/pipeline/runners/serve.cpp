// runServe: the experiment's setup for one method (RunSetup, its PluginSet), the driver, the
// cycle compute (Observer, computeFields and the method step runMethod: the stages of `ablate`,
// `robustness` and `drive`), the ServeLoop and the run folder's record log (serve.jsonl,
// records/record_log.hpp).
#include "orfield/pipeline/runners/serve.hpp"

#include <any>

#include "orfield/io/atomic_file.hpp"
#include "orfield/observe/observer.hpp"
#include "orfield/pipeline/records/record_log.hpp"
#include "orfield/pipeline/records/run_info.hpp"
#include "orfield/pipeline/records/serve_record.hpp"
#include "orfield/pipeline/stages/frame_stages.hpp"
#include "orfield/pipeline/stages/method_step.hpp"
#include "orfield/pipeline/stages/run_setup.hpp"

namespace fs = std::filesystem;

namespace orfield::pipeline {
namespace {

// The served method's compute of one frame. Runs on the serve worker only, one frame at a
// time, so the observer's history and the planner's state need no lock.
class MethodCompute {
 public:
  MethodCompute(const RunSetup& setup, std::uint64_t seed, std::shared_ptr<spdlog::logger> logger)
      : setup_(setup), observer_(setup.observation), seed_(seed), logger_(std::move(logger)) {}

  CycleOutput operator()(const std::shared_ptr<const core::Frame>& frame) {
    const auto& [field_id, planner_id] = setup_.pairs.front();
    const MethodStep step{field_id, planner_id, setup_.settings.time_budget_ms,
                          seed_ + static_cast<std::uint64_t>(frame->index), &state_};
    CycleOutput out;
    auto obs = observer_.observe(frame);
    if (!obs) {
      out.status = failedBeforeMethod(StepStatus::kObserveFailed, obs.status()).failure(step);
      return out;
    }
    out.observation = std::move(obs.value());
    FrameFields fields = computeFields(setup_.plugins, fieldIdsOf(field_id), *out.observation,
                                       "frame " + std::to_string(frame->index), *logger_);
    MethodOutcome outcome = runMethod(setup_.plugins, step, *out.observation, fields);
    out.status = outcome.failure(step);
    if (outcome.status == StepStatus::kFieldFailed) return out;
    if (outcome.field) out.field = std::move(fields.at(field_id).field);
    out.path = std::move(outcome.result.path);
    return out;
  }

 private:
  const RunSetup& setup_;
  observe::Observer observer_;
  std::uint64_t seed_;
  std::shared_ptr<spdlog::logger> logger_;
  std::any state_;  // the planner's PlanRequest::state across frames
};

core::Expected<RunSetup> serveSetup(const config::Experiment& experiment, plugin::PluginHost& host,
                                    const ServeOptions& options,
                                    const std::shared_ptr<spdlog::logger>& logger) {
  if (!experiment.driver)
    return core::failedPrecondition(experiment.file.string() +
                                    ": no driver: section (serve needs the driver that delivers "
                                    "the scans and takes the paths)");
  // Online: the route is localised from the past only. The simulator's car starts at its route's
  // start (a closed tour passes its start again later).
  if (!options.method.empty()) {
    auto pairs = selectPairs(experiment, {options.method});
    if (!pairs) {  // the selection's message names --only: say --method
      std::string m = pairs.status().message();
      if (m.rfind("--only", 0) == 0) m = "--method" + m.substr(6);
      return core::Status(pairs.status().code(), experiment.file.string() + ": " + m);
    }
  }
  const bool sim = experiment.driver->type == "sim";
  auto setup = RunSetup::create(experiment, host,
                                options.method.empty() ? std::vector<std::string>{}
                                                       : std::vector<std::string>{options.method},
                                logger, [sim](observe::ObserverParams* p) {
                                  p->route_alignment = observe::RouteAlignment::kCausal;
                                  p->route.first_match_at_start = sim;
                                  return core::Status::ok();
                                });
  if (!setup) return setup.status();
  if (setup->pairs.size() != 1) {
    std::string names;
    for (std::size_t i = 0; i < setup->pairs.size(); ++i)
      names += (i ? ", " : "") + setup->methodName(i);
    return core::invalidArgument(
        experiment.file.string() + ": serve runs one method; " +
        (options.method.empty() ? "the config has " : "--method " + options.method + " keeps ") +
        std::to_string(setup->pairs.size()) + " (" + names +
        "): name one with --method FIELD/PLANNER");
  }
  return setup;
}

core::Status writeRunFiles(const config::Experiment& experiment, const RunSetup& setup,
                           const ServeOptions& options) {
  const fs::path& dir = options.out_dir;
  std::error_code ec;
  if (fs::exists(dir / "serve.jsonl", ec))
    return core::failedPrecondition(dir.string() +
                                    " holds the serve.jsonl of an earlier serve; use a new --out "
                                    "folder");
  return writeRecordsRunFiles(
      dir, experiment.name, config::effectiveConfigText(experiment), setup.pairs,
      "orfield serve: one record per cycle in serve.jsonl, the figures in serve_summary.json "
      "(deadline " +
          std::to_string(static_cast<int>(options.loop.deadline_ms)) + " ms)");
}

}  // namespace

core::Status ServeOptions::validate() const {
  if (out_dir.empty()) return core::invalidArgument("serve: no run folder (--out)");
  return loop.validate().withContext("serve");
}

core::Expected<ServeSummary> runServe(const config::Experiment& experiment,
                                      plugin::PluginHost& host, const ServeOptions& options,
                                      const std::shared_ptr<spdlog::logger>& logger) {
  ORFIELD_RETURN_IF_ERROR(options.validate());
  auto setup = serveSetup(experiment, host, options, logger);
  if (!setup) return setup.status();
  auto log = RecordLog<ServeCycleRecord>::open(options.out_dir, serveRowFormat());
  if (!log) return log.status();
  ORFIELD_RETURN_IF_ERROR(writeRunFiles(experiment, setup.value(), options));
  auto driver = PluginSet::createDriver(experiment, host, logger);
  if (!driver) return driver.status();
  ORFIELD_RETURN_IF_ERROR(log->resume({}));  // a new serve.jsonl
  core::Status write_failed = core::Status::ok();
  auto sink = [&](const ServeCycleRecord& r) {
    const core::Status st = log->append({r});
    if (!st.isOk() && write_failed.isOk()) logger->error("serve: {}", st.message());
    if (write_failed.isOk()) write_failed = st;
  };
  const std::string method = setup->methodName(0);
  logger->info("serve: {} on the {} driver, deadline {} ms, record {}", method,
               experiment.driver->type, options.loop.deadline_ms,
               (options.out_dir / "serve.jsonl").string());
  ServeSummary summary;
  {
    MethodCompute compute(setup.value(), experiment.seed, logger);
    ServeLoop loop(*driver.value(), std::ref(compute), options.loop, method, sink, logger);
    summary = loop.run();
    // Written before the loop waits for a planner that may still run (a stalled cycle).
    ORFIELD_RETURN_IF_ERROR(
        io::writeFileAtomic(options.out_dir / "serve_summary.json", toJson(summary)));
  }
  log->close();
  if (!write_failed.isOk()) return write_failed.withContext("serve.jsonl");
  return summary;
}

}  // namespace orfield::pipeline
