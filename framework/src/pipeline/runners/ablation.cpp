#include "orfield/pipeline/runners/ablation.hpp"

#include <cstdio>
#include <set>

#include "orfield/eval/category.hpp"
#include "orfield/io/atomic_file.hpp"
#include "orfield/observe/observer.hpp"
#include "orfield/observe/route_fit.hpp"
#include "orfield/observe/scan_history.hpp"
#include "orfield/pipeline/records/result_sink.hpp"
#include "orfield/pipeline/records/row_evaluation.hpp"
#include "orfield/pipeline/reports/run_viz.hpp"
#include "orfield/pipeline/reports/summary.hpp"
#include "orfield/pipeline/runners/progress.hpp"
#include "orfield/pipeline/stages/frame_stages.hpp"
#include "orfield/pipeline/stages/frame_stream.hpp"
#include "orfield/pipeline/stages/method_step.hpp"
#include "orfield/pipeline/stages/run_setup.hpp"
#include "orfield/pipeline/stages/sequence_alignment.hpp"

#include "../stages/elapsed.hpp"

namespace fs = std::filesystem;

namespace orfield::pipeline {
namespace {

// route_<sequence>.csv (map frame, metres) for the trajectory pictures, once per sequence.
class RouteFiles {
 public:
  explicit RouteFiles(fs::path dir) : dir_(std::move(dir)) {}
  core::Status writeOnce(const core::Frame& frame) {
    if (!frame.route || written_.count(frame.sequence)) return core::Status::ok();
    std::string text = "x_m,y_m\n";
    char buf[64];
    for (const Eigen::Vector2d& p : frame.route->points) {
      std::snprintf(buf, sizeof buf, "%.3f,%.3f\n", p.x(), p.y());
      text += buf;
    }
    written_.insert(frame.sequence);
    return io::writeFileAtomic(dir_ / ("route_" + frame.sequence + ".csv"), text);
  }

 private:
  fs::path dir_;
  std::set<std::string> written_;
};

// The route-to-trajectory check of every sequence (issue 16 item 8), on the whole streamed
// trajectory, resumed and other shards' frames included: a route far from it (the causal
// localiser then finds no match and every row fails) or reversed is warned about at the end of
// the sequence, naming the distance or the cosine.
class RouteCheck {
 public:
  RouteCheck(AblationSummary* summary, spdlog::logger& logger)
      : summary_(summary), logger_(logger) {}
  void add(const core::Frame& frame) {
    if (frame.sequence != sequence_) finish();
    sequence_ = frame.sequence;
    if (!route_) route_ = frame.route;
    trajectory_.points.push_back(frame.pose.translation().head<2>());
  }
  void finish() {
    if (route_ && route_->size() >= 2 && !trajectory_.points.empty()) {
      const observe::RouteFit fit = observe::assessRouteFit(trajectory_, *route_);
      const std::string what = "sequence " + sequence_;
      std::optional<std::string> warning = observe::routeDirectionWarning(fit, what);
      const core::Status far = observe::checkRouteDistance(fit, what);
      if (!far.isOk()) warning = far.message();
      if (warning) {
        logger_.warn("{}", *warning);
        summary_->route_warnings.push_back(*warning);
      }
    }
    trajectory_.points.clear();
    route_.reset();
  }

 private:
  AblationSummary* summary_;
  spdlog::logger& logger_;
  std::string sequence_;
  std::shared_ptr<const core::Path> route_;
  core::Path trajectory_;
};

// One frame through the stages: observation, each field once, every pair's plan and metrics, the
// pictures. Returns the frame's rows in pair order.
class FrameEvaluator {
 public:
  FrameEvaluator(const config::Experiment& experiment, const RunSetup& setup, RunViz& viz,
                 spdlog::logger& logger)
      : experiment_(experiment), setup_(setup), viz_(viz), logger_(logger) {}

  // The rows of a frame the driver could not read: status read_failed, no metrics.
  std::vector<ResultRecord> readFailed(const FrameReadFailure& failure) const {
    core::Frame frame;
    frame.sequence = failure.sequence;
    frame.index = failure.index;
    std::vector<ResultRecord> rows = blankRows(frame, core::Pose2{});
    const MethodOutcome failed = failedBeforeMethod(StepStatus::kReadFailed, failure.status);
    for (ResultRecord& r : rows) {
      r.status = failed.rowStatus();
      r.message = failed.error.toString();
      r.category = "unknown";
    }
    return rows;
  }

  std::vector<ResultRecord> evaluate(observe::Observer& observer,
                                     const std::shared_ptr<const core::Frame>& frame,
                                     const PoseHistory& past) {
    if (frame->sequence != sequence_) {  // the planners' history ends with its sequence
      states_.clear();
      sequence_ = frame->sequence;
    }
    const core::Pose2 ego = core::toPose2(frame->pose);
    std::vector<ResultRecord> rows = blankRows(*frame, ego);
    const auto t_obs = Clock::now();
    viz_ms_ = 0.0;  // pictures are not part of the frame's cost
    auto observation = observer.observe(frame);
    const double observe_ms = msSince(t_obs);
    if (!observation) {
      const MethodOutcome failed =
          failedBeforeMethod(StepStatus::kObserveFailed, observation.status());
      for (ResultRecord& r : rows) {
        r.status = failed.rowStatus();
        r.message = failed.error.toString();
        r.category = "unknown";
      }
      logger_.warn("frame {}: {}", frame->index, observation.status().toString());
    } else {
      evaluateObservation(*frame, observation.value(), ego, past, observe_ms, &rows);
    }
    const double frame_ms = msSince(t_obs) - viz_ms_;
    for (ResultRecord& r : rows) r.times.frame_ms = frame_ms;
    return rows;
  }

 private:
  std::vector<ResultRecord> blankRows(const core::Frame& frame, const core::Pose2& ego) const {
    std::vector<ResultRecord> rows(setup_.pairs.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
      rows[i].sequence = frame.sequence;
      rows[i].frame = frame.index;
      rows[i].pair = static_cast<int>(i);
      rows[i].field = setup_.pairs[i].first;
      rows[i].planner = setup_.pairs[i].second;
      rows[i].ego_in_map = ego;
    }
    return rows;
  }

  void evaluateObservation(const core::Frame& frame, const core::Observation& obs,
                           const core::Pose2& ego, const PoseHistory& past, double observe_ms,
                           std::vector<ResultRecord>* rows) {
    const std::string category = eval::observationCategory(obs);
    core::Path truth;
    if (setup_.settings.metrics_enabled) {
      truth = cutGroundTruth(past.poses(), ego, frame.ground_truth->future_ego,
                             setup_.settings.ground_truth);
    }
    const FrameFields fields = computeFields(setup_.plugins, setup_.field_ids, obs,
                                             "frame " + std::to_string(frame.index), logger_);
    const bool draw = viz_.wants();
    for (ResultRecord& row : *rows) {
      row.category = category;
      row.times.observe_ms = observe_ms;
      row.ground_truth_length_m = truth.lengthM();
      evaluatePair(frame, obs, fields, truth, draw, &row);
    }
    if (draw) {
      const auto tv = Clock::now();
      viz_.drawFrame(frame.sequence, frame.index, obs, truth, fields, *rows);
      viz_ms_ += msSince(tv);
    }
  }

  // The pair's method step, its row: status (rowStatus), message, path, metrics and pictures.
  // Rows with a plan (ok, empty_path) keep the planner's note and are scored as they come.
  void evaluatePair(const core::Frame& frame, const core::Observation& obs,
                    const FrameFields& fields, const core::Path& truth, bool draw,
                    ResultRecord* row) {
    const MethodStep step{row->field, row->planner, setup_.settings.time_budget_ms,
                          experiment_.seed + static_cast<std::uint64_t>(frame.index),
                          states_.of(row->field, row->planner)};
    MethodOutcome outcome = runMethod(setup_.plugins, step, obs, fields);
    row->times.field_ms = outcome.field_ms;
    row->times.plan_ms = outcome.plan_ms;
    row->status = outcome.rowStatus();
    const bool planned = outcome.ok() || outcome.status == StepStatus::kEmptyPath;
    if (!planned) {
      row->message = outcome.error.toString();
      if (outcome.status == StepStatus::kPlanFailed) {
        logger_.warn("frame {}: {}: {}", frame.index,
                     config::Experiment::methodName(row->field, row->planner),
                     outcome.error.toString());
      }
      return;
    }
    row->message = outcome.result.debug.note;
    row->path = outcome.result.path;
    if (setup_.settings.metrics_enabled) scoreRow(truth, setup_.settings.metric, row);
    if (draw) {
      const auto tv = Clock::now();
      const core::OrField* field = outcome.field ? &outcome.field->field : nullptr;
      viz_.drawPlan(frame.sequence, frame.index, *row, field, outcome.result, obs);
      viz_ms_ += msSince(tv);
    }
  }

  const config::Experiment& experiment_;
  const RunSetup& setup_;
  RunViz& viz_;
  spdlog::logger& logger_;
  double viz_ms_ = 0.0;
  PairStates states_;     // PlanRequest::state per (field, planner), cleared per sequence
  std::string sequence_;  // the sequence the states belong to
};

core::Status checkGroundTruth(const config::Experiment& experiment, const RunSetup& setup,
                              const core::Frame& frame) {
  if (!setup.settings.metrics_enabled || frame.ground_truth) return core::Status::ok();
  return core::failedPrecondition(
      "driver '" + experiment.driver->type + "' delivers no ground truth (frame " +
      std::to_string(frame.index) +
      "), but evaluation.metrics asks for metrics: set the driver's ground_truth: true, or "
      "evaluation: {metrics: none}");
}

// The frames the driver could not read since the last call: each of this shard's and not yet in
// the folder costs its rows (read_failed); the run goes on.
core::Status writeReadFailures(FrameStream& stream, ShardedFrames& mine,
                               const FrameEvaluator& evaluator, ResultSink& sink,
                               AblationSummary* summary) {
  for (const FrameReadFailure& failure : stream.takeReadFailures()) {
    if (!mine.take(failure.index) || sink.done(failure.sequence, failure.index)) continue;
    ORFIELD_RETURN_IF_ERROR(sink.append(evaluator.readFailed(failure)));
  }
  summary->frames_read_failed = stream.readFailures();
  return core::Status::ok();
}

// The frame loop: streams the driver, skips frames of other shards and frames already in the
// folder (they still enter the observer's history), evaluates the rest and appends their rows. A
// frame the driver could not read gets read_failed rows and enters no history. A driver that
// seeks reads whole only the evaluated frames and their scan history; the skipped ones come
// pose-only (FrameStream::planReads), which is all the history takes from them.
core::Status evaluateFrames(const config::Experiment& experiment, const RunSetup& setup,
                            const AblationOptions& options, plugin::Driver& driver,
                            observe::Observer& observer, ResultSink& sink, AblationSummary* summary,
                            const std::shared_ptr<spdlog::logger>& logger) {
  ShardedFrames mine(options.frames, options.shard);
  Progress progress("frames", mine.expectedCount(driver.frameCount()), options.progress);
  RunViz viz(options.out_dir / "viz", setup.settings.viz_every, setup.settings.viz_max_frames);
  FrameEvaluator evaluator(experiment, setup, viz, *logger);
  FrameStream stream(driver, logger);
  const ReadPlan plan{
      options.frames, options.shard, observe::scanHistoryFrames(observer.params().past_scans),
      [&sink](const std::string& seq, std::int64_t i) { return sink.done(seq, i); }};
  auto seeking = stream.planReads(plan);
  if (!seeking) return seeking.status();
  RouteFiles routes(options.out_dir);
  RouteCheck route_check(summary, *logger);
  PoseHistory past;
  std::int64_t handled = 0, resumed_seen = 0;
  for (;;) {
    auto next = stream.next();
    summary->driver_errors = stream.errors();
    summary->frames_read_whole = stream.wholeReads();
    ORFIELD_RETURN_IF_ERROR(writeReadFailures(stream, mine, evaluator, sink, summary));
    if (!next) return next.status();
    const std::shared_ptr<core::Frame> frame = next.value();
    if (!frame) break;
    route_check.add(*frame);
    const core::Pose2 ego = core::toPose2(frame->pose);
    const bool is_mine = mine.take(frame->index);
    ORFIELD_RETURN_IF_ERROR(routes.writeOnce(*frame));
    if (!is_mine || sink.done(frame->sequence, frame->index)) {
      if (is_mine) progress.update(++handled, ++resumed_seen);
      observer.remember(frame);
      past.push(ego);
      continue;
    }
    if (!stream.lastWasWhole()) {
      return core::internalError("frame stream: frame " + std::to_string(frame->index) +
                                 " to evaluate was read pose-only (its read plan disagrees)");
    }
    ORFIELD_RETURN_IF_ERROR(checkGroundTruth(experiment, setup, *frame));
    std::vector<ResultRecord> rows = evaluator.evaluate(observer, frame, past);
    for (ResultRecord& r : rows) r.times.read_ms = stream.lastReadMs();
    ORFIELD_RETURN_IF_ERROR(sink.append(rows));
    ++summary->frames_evaluated;
    progress.update(++handled, resumed_seen);
    past.push(ego);
  }
  route_check.finish();
  progress.finish();
  return core::Status::ok();
}

// Re-running a run folder's config.yaml: says which selection that run was invoked with.
void logRecordedSelection(const config::Experiment& experiment, const RunSelection& now,
                          spdlog::logger& logger) {
  const auto before = recordedSelection(experiment.file);
  if (!before) return;
  if (*before == now) {
    logger.info("{} is a run folder's config; its run used the same selection ({})",
                experiment.file.string(), selectionFlags(*before));
  } else {
    logger.warn(
        "{} is a run folder's config; its run used {}, this one {}: pass the recorded flags to "
        "reproduce its rows",
        experiment.file.string(), selectionFlags(*before), selectionFlags(now));
  }
}

RunInfo runInfoOf(const config::Experiment& experiment, const RunSetup& setup) {
  RunInfo info;
  info.name = experiment.name;
  info.definition = setup.settings.metric.definition;
  info.metrics_enabled = setup.settings.metrics_enabled;
  info.pairs = setup.pairs;
  info.config_hashes = pairConfigHashes(experiment, setup.pairs);
  return info;
}

// run.json's notes, the summaries and the sequence pictures from every row of the folder.
core::Status writeRunResults(const AblationOptions& options, const RunSetup& setup,
                             const std::vector<ResultRecord>& records,
                             const AblationSummary& summary, RunInfo info) {
  if (summary.read_failed_rows > 0) {
    info.notes.push_back(std::to_string(summary.read_failed_rows) +
                         " rows have status read_failed: the driver could not read their frame "
                         "(see the log)");
  }
  if (summary.driver_errors > summary.frames_read_failed) {
    info.notes.push_back(std::to_string(summary.driver_errors - summary.frames_read_failed) +
                         " other driver errors (retried; see the log)");
  }
  for (const std::string& warning : summary.route_warnings) info.notes.push_back(warning);
  if (summary.unreadable_lines > 0) {
    info.notes.push_back(std::to_string(summary.unreadable_lines) +
                         " lines of metrics.jsonl could not be read back and were dropped");
  }
  if (options.shard.count > 1) {
    info.notes.push_back("shard " + std::to_string(options.shard.index) + "/" +
                         std::to_string(options.shard.count) +
                         " only: merge the shards with `orfield merge`");
  }
  ORFIELD_RETURN_IF_ERROR(writeRunInfo(options.out_dir, info));
  if (!options.summaries) return core::Status::ok();
  auto fused = writeSequencePictures(options.out_dir, records, info, setup.settings);
  if (!fused) return fused.status();
  return writeSummaries(options.out_dir, records, info, fused.value());
}

}  // namespace

core::Expected<AblationSummary> runAblation(const config::Experiment& experiment,
                                            plugin::PluginHost& host,
                                            const AblationOptions& options,
                                            const std::shared_ptr<spdlog::logger>& logger) {
  auto setup = RunSetup::create(experiment, host, options.only, logger);
  if (!setup) return setup.status();
  observe::Observer observer(setup->observation);
  if (setup->observation.route_alignment == observe::RouteAlignment::kDtw) {
    auto pre = PluginSet::createDriver(experiment, host, logger);
    if (!pre) return pre.status();
    ORFIELD_RETURN_IF_ERROR(alignRouteByDtw(*pre.value(), &observer, *logger));
  }
  auto driver = PluginSet::createDriver(experiment, host, logger);
  if (!driver) return driver.status();

  RunInfo info = runInfoOf(experiment, setup.value());
  info.provenance = runProvenance(experiment, host, setup->plugins);
  info.provenance.selection = runSelection(options.frames, options.shard, options.only);
  logRecordedSelection(experiment, info.provenance.selection, *logger);
  auto sink = ResultSink::open(options.out_dir, setup->pairs, setup->settings.metric.definition,
                               *logger, info.config_hashes);
  if (!sink) return sink.status();
  AblationSummary summary;
  summary.frames_resumed = sink->framesResumed();
  summary.dropped_partial_lines = sink->droppedPartialLines();
  ORFIELD_RETURN_IF_ERROR(io::writeFileAtomic(options.out_dir / "config.yaml",
                                              config::effectiveConfigText(experiment)));
  ORFIELD_RETURN_IF_ERROR(writeRunInfo(options.out_dir, info));

  ORFIELD_RETURN_IF_ERROR(evaluateFrames(experiment, setup.value(), options, *driver.value(),
                                         observer, sink.value(), &summary, logger));
  auto records = sink->finish();
  if (!records) return records.status();
  summary.rows = static_cast<std::int64_t>(records->size());
  summary.unreadable_lines = sink->unreadableLinesAtFinish();
  for (const ResultRecord& r : records.value()) {
    summary.failed_rows += r.failed() ? 1 : 0;
    summary.read_failed_rows += r.status == "read_failed" ? 1 : 0;
    summary.non_finite_rows += !r.failed() && r.hasNonFiniteMetric() ? 1 : 0;
  }
  ORFIELD_RETURN_IF_ERROR(writeRunResults(options, setup.value(), records.value(), summary, info));
  return summary;
}

}  // namespace orfield::pipeline
