#include "orfield/pipeline/ablation.hpp"

#include <chrono>
#include <cstdio>
#include <deque>
#include <fstream>
#include <map>
#include <set>

#include "orfield/eval/category.hpp"
#include "orfield/eval/ground_truth.hpp"
#include "orfield/io/atomic_file.hpp"
#include "orfield/observe/observer.hpp"
#include "orfield/pipeline/evaluation_settings.hpp"
#include "orfield/pipeline/plugin_set.hpp"
#include "orfield/pipeline/progress.hpp"
#include "orfield/pipeline/result_record.hpp"
#include "orfield/pipeline/run_viz.hpp"
#include "orfield/pipeline/summary.hpp"

namespace fs = std::filesystem;

namespace orfield::pipeline {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

core::Expected<std::int64_t> parseInt(const std::string& text, const std::string& what) {
  try {
    std::size_t used = 0;
    const long long v = std::stoll(text, &used);
    if (used != text.size()) throw std::invalid_argument(text);
    return static_cast<std::int64_t>(v);
  } catch (const std::exception&) {
    return core::invalidArgument(what + ": '" + text + "' is not an integer");
  }
}

// The ground-truth future of the current frame, cut as the reference does: past poses from the
// frames seen so far, future points from the driver's ground truth.
core::Path cutGroundTruth(const std::deque<core::Pose2>& past, const core::Pose2& ego,
                          const core::Path& future_ego, const eval::GroundTruthParams& params) {
  std::vector<core::Pose2> poses(past.begin(), past.end());
  const std::size_t index = poses.size();
  poses.push_back(ego);
  for (const Eigen::Vector2d& p : future_ego.points) {
    if (p.norm() < 1e-9) continue;  // the ego itself
    const Eigen::Vector2d m = ego.transform(p);
    poses.push_back({m.x(), m.y(), 0.0});
  }
  return eval::futureTrajectory(poses, index, params);
}

std::string routeFileName(const std::string& sequence) { return "route_" + sequence + ".csv"; }

core::Status writeRoute(const fs::path& dir, const std::string& sequence, const core::Path& route) {
  std::string text = "x_m,y_m\n";
  char buf[64];
  for (const Eigen::Vector2d& p : route.points) {
    std::snprintf(buf, sizeof buf, "%.3f,%.3f\n", p.x(), p.y());
    text += buf;
  }
  return io::writeFileAtomic(dir / routeFileName(sequence), text);
}

struct FieldResult {
  core::OrField field;
  core::Status status;
  double ms = 0.0;
};

}  // namespace

bool FrameSelection::contains(std::int64_t index) const {
  if (index < begin || (end >= 0 && index >= end)) return false;
  return (index - begin) % step == 0;
}

core::Expected<FrameSelection> FrameSelection::parse(const std::string& text) {
  FrameSelection s;
  std::vector<std::string> parts(1);
  for (char c : text) {
    if (c == ':')
      parts.emplace_back();
    else
      parts.back() += c;
  }
  if (parts.size() > 3) return core::invalidArgument("--frames '" + text + "': expected A:B:STEP");
  auto read = [&](std::size_t i, std::int64_t* out) -> core::Status {
    if (i >= parts.size() || parts[i].empty()) return core::Status::ok();
    auto v = parseInt(parts[i], "--frames '" + text + "'");
    if (!v) return v.status();
    *out = v.value();
    return core::Status::ok();
  };
  ORFIELD_RETURN_IF_ERROR(read(0, &s.begin));
  ORFIELD_RETURN_IF_ERROR(read(1, &s.end));
  ORFIELD_RETURN_IF_ERROR(read(2, &s.step));
  if (s.begin < 0) return core::invalidArgument("--frames '" + text + "': A must be >= 0");
  if (s.step < 1) return core::invalidArgument("--frames '" + text + "': STEP must be >= 1");
  if (s.end >= 0 && s.end <= s.begin && parts.size() > 1 && !parts[1].empty())
    return core::invalidArgument("--frames '" + text + "': B must be greater than A");
  return s;
}

core::Expected<Shard> Shard::parse(const std::string& text) {
  const auto slash = text.find('/');
  if (slash == std::string::npos)
    return core::invalidArgument("--shard '" + text + "': expected I/N");
  auto i = parseInt(text.substr(0, slash), "--shard");
  auto n = parseInt(text.substr(slash + 1), "--shard");
  if (!i) return i.status();
  if (!n) return n.status();
  if (n.value() < 1 || i.value() < 0 || i.value() >= n.value())
    return core::invalidArgument("--shard '" + text + "': need 0 <= I < N");
  return Shard{static_cast<int>(i.value()), static_cast<int>(n.value())};
}

core::Expected<std::vector<std::pair<std::string, std::string>>> selectPairs(
    const config::Experiment& experiment, const std::vector<std::string>& only) {
  if (experiment.ablation.empty()) {
    return core::invalidArgument(experiment.file.string() +
                                 ": the ablation has no pairs (no fields or no planners)");
  }
  if (only.empty()) return experiment.ablation;
  std::vector<std::pair<std::string, std::string>> out;
  std::set<std::string> used;
  for (const auto& pair : experiment.ablation) {
    const std::string method = config::Experiment::methodName(pair.first, pair.second);
    for (const std::string& o : only) {
      if (o == pair.first || o == pair.second || o == method) {
        out.push_back(pair);
        used.insert(o);
        break;
      }
    }
  }
  for (const std::string& o : only) {
    if (!used.count(o)) {
      std::string known;
      for (const auto& [f, p] : experiment.ablation)
        known += (known.empty() ? "" : ", ") + config::Experiment::methodName(f, p);
      return core::invalidArgument("--only '" + o +
                                   "' matches no field id, planner id or method of the "
                                   "ablation; methods: " +
                                   known);
    }
  }
  return out;
}

core::Expected<AblationSummary> runAblation(const config::Experiment& experiment,
                                            plugin::PluginHost& host,
                                            const AblationOptions& options,
                                            const std::shared_ptr<spdlog::logger>& logger) {
  auto settings_or = EvaluationSettings::fromYaml(experiment.evaluation);
  if (!settings_or) return settings_or.status().withContext(experiment.file.string());
  const EvaluationSettings settings = settings_or.value();
  auto observer_params = observe::ObserverParams::fromYaml(experiment.observation);
  if (!observer_params) return observer_params.status().withContext(experiment.file.string());
  auto pairs_or = selectPairs(experiment, options.only);
  if (!pairs_or) return pairs_or.status();
  const auto pairs = pairs_or.value();
  const int pair_count = static_cast<int>(pairs.size());

  auto plugins = PluginSet::create(experiment, host, pairs, logger);
  if (!plugins) return plugins.status();
  // The fields the pairs use, each computed once per frame.
  const std::vector<std::string> field_ids = usedFieldIds(pairs);

  observe::Observer observer(observer_params.value());
  // The paper's evaluation alignment needs the whole trajectory: stream the driver once first.
  if (observer_params->route_alignment == observe::RouteAlignment::kDtw) {
    auto pre = PluginSet::createDriver(experiment, host, logger);
    if (!pre) return pre.status();
    std::vector<std::int64_t> indices;
    core::Path trajectory;
    std::shared_ptr<const core::Path> route;
    for (;;) {
      core::Frame frame;
      const core::Status st = pre.value()->next(&frame);
      if (st.code() == core::StatusCode::kEndOfData) break;
      if (!st.isOk()) return st.withContext("route alignment pass");
      indices.push_back(frame.index);
      trajectory.points.push_back(frame.pose.translation().head<2>());
      if (!route) route = frame.route;
    }
    if (route && !indices.empty()) {
      const std::vector<std::size_t> matched = observe::dtwAlign(trajectory, *route);
      std::vector<std::size_t> per_index(static_cast<std::size_t>(indices.back()) + 1, 0);
      std::size_t k = 0;
      for (std::size_t i = 0; i < per_index.size(); ++i) {
        while (k + 1 < indices.size() && indices[k + 1] <= static_cast<std::int64_t>(i)) ++k;
        per_index[i] = matched[k];
      }
      observer.setDtwAlignment(std::move(per_index));
      logger->info("route alignment: DTW over {} poses and {} route points", indices.size(),
                   route->size());
    }
  }
  auto driver_or = PluginSet::createDriver(experiment, host, logger);
  if (!driver_or) return driver_or.status();
  plugin::Driver& driver = *driver_or.value();

  // Resume: keep every complete frame already in the folder, drop a partial one.
  AblationSummary summary;
  const fs::path jsonl_path = options.out_dir / "metrics.jsonl";
  auto existing = readRecords(jsonl_path);
  if (!existing) return existing.status();
  summary.dropped_partial_lines = existing->dropped_lines;
  std::vector<ResultRecord> kept;
  std::set<std::pair<std::string, std::int64_t>> done;
  {
    std::map<std::pair<std::string, std::int64_t>, int> per_frame;
    for (const ResultRecord& r : existing->records) {
      if (r.pair >= pair_count || pairs[r.pair].first != r.field ||
          pairs[r.pair].second != r.planner) {
        return core::failedPrecondition(
            jsonl_path.string() + " holds rows of another ablation (pair " +
            std::to_string(r.pair) + " = " + r.field + "/" + r.planner +
            "); resume with the same config and --only, or use a new --out folder");
      }
      ++per_frame[{r.sequence, r.frame}];
    }
    for (const ResultRecord& r : existing->records) {
      if (per_frame[{r.sequence, r.frame}] == pair_count) kept.push_back(r);
    }
    sortRecords(&kept);
    for (const ResultRecord& r : kept) done.insert({r.sequence, r.frame});
    summary.frames_resumed = static_cast<std::int64_t>(done.size());
    if (!existing->records.empty() || summary.dropped_partial_lines > 0) {
      logger->info("resuming {}: {} complete frames kept, {} rows of a partial frame dropped",
                   options.out_dir.string(), done.size(),
                   existing->records.size() - kept.size() + summary.dropped_partial_lines);
    }
  }
  ORFIELD_RETURN_IF_ERROR(writeRecordFiles(options.out_dir, kept, settings.metric.definition));
  ORFIELD_RETURN_IF_ERROR(io::writeFileAtomic(options.out_dir / "config.yaml",
                                              config::effectiveConfigText(experiment)));
  RunInfo info;
  info.name = experiment.name;
  info.definition = settings.metric.definition;
  info.metrics_enabled = settings.metrics_enabled;
  info.pairs = pairs;
  ORFIELD_RETURN_IF_ERROR(writeRunInfo(options.out_dir, info));

  std::ofstream jsonl(jsonl_path, std::ios::app);
  std::ofstream csv(options.out_dir / "results.csv", std::ios::app);
  if (!jsonl || !csv) return core::ioError(options.out_dir.string() + ": cannot append results");

  const std::int64_t total = driver.frameCount();
  std::int64_t expected = -1;
  if (total >= 0) {
    expected = 0;
    for (std::int64_t i = 0; i < total; ++i) expected += options.frames.contains(i) ? 1 : 0;
    expected = (expected + options.shard.count - 1 - options.shard.index) / options.shard.count;
  }
  Progress progress("frames", expected, options.progress);
  RunViz viz(options.out_dir / "viz", settings.viz_every, settings.viz_max_frames);

  std::deque<core::Pose2> past;
  std::set<std::string> routes_written;
  std::int64_t selected = 0, handled = 0, resumed_seen = 0;
  int consecutive_driver_errors = 0;
  for (;;) {
    auto frame = std::make_shared<core::Frame>();
    const auto t_read = Clock::now();
    const core::Status st = driver.next(frame.get());
    const double read_ms = msSince(t_read);
    if (st.code() == core::StatusCode::kEndOfData) break;
    if (!st.isOk()) {
      ++summary.driver_errors;
      logger->error("driver: {}", st.toString());
      if (++consecutive_driver_errors >= 10) {
        return st.withContext("driver failed 10 frames in a row, stopping; last error");
      }
      continue;
    }
    consecutive_driver_errors = 0;
    const core::Pose2 ego = core::toPose2(frame->pose);
    const bool in_selection = options.frames.contains(frame->index);
    const bool mine = in_selection && (selected++ % options.shard.count) == options.shard.index;
    if (frame->route && !routes_written.count(frame->sequence)) {
      ORFIELD_RETURN_IF_ERROR(writeRoute(options.out_dir, frame->sequence, *frame->route));
      routes_written.insert(frame->sequence);
    }
    if (!mine || done.count({frame->sequence, frame->index})) {
      if (mine) ++resumed_seen;
      if (mine) progress.update(++handled, resumed_seen);
      observer.remember(frame);
      past.push_back(ego);
      if (past.size() > 600) past.pop_front();
      continue;
    }
    if (settings.metrics_enabled && !frame->ground_truth) {
      return core::failedPrecondition(
          "driver '" + experiment.driver->type + "' delivers no ground truth (frame " +
          std::to_string(frame->index) +
          "), but evaluation.metrics asks for metrics: set the driver's ground_truth: true, or "
          "evaluation: {metrics: none}");
    }

    std::vector<ResultRecord> rows(pairs.size());
    for (int i = 0; i < pair_count; ++i) {
      rows[i].sequence = frame->sequence;
      rows[i].frame = frame->index;
      rows[i].pair = i;
      rows[i].field = pairs[i].first;
      rows[i].planner = pairs[i].second;
      rows[i].ego_in_map = ego;
    }
    const auto t_obs = Clock::now();
    double viz_ms = 0.0;  // pictures are not part of the frame's cost
    auto observation = observer.observe(frame);
    const double observe_ms = msSince(t_obs);
    if (!observation) {
      for (ResultRecord& r : rows) {
        r.status = "observe_failed";
        r.message = observation.status().toString();
        r.category = "unknown";
      }
      logger->warn("frame {}: {}", frame->index, observation.status().toString());
    } else {
      const core::Observation& obs = observation.value();
      const std::string category = obs.route_window.size() >= 2
                                       ? std::string(eval::categoryName(eval::categorizeRoute(
                                             obs.route_window, obs.route_matched)))
                                       : "unknown";
      core::Path truth;
      if (settings.metrics_enabled) {
        truth = cutGroundTruth(past, ego, frame->ground_truth->future_ego, settings.ground_truth);
      }
      std::map<std::string, FieldResult> fields;
      for (const std::string& id : field_ids) {
        FieldResult fr;
        const auto t0 = Clock::now();
        fr.status = plugins->field(id)->compute(obs, &fr.field);
        fr.ms = msSince(t0);
        if (!fr.status.isOk()) {
          logger->warn("frame {}: field {}: {}", frame->index, id, fr.status.toString());
        }
        fields.emplace(id, std::move(fr));
      }
      const bool draw = viz.wants();
      for (int i = 0; i < pair_count; ++i) {
        ResultRecord& row = rows[i];
        row.category = category;
        row.times.observe_ms = observe_ms;
        row.ground_truth_length_m = truth.lengthM();
        const FieldResult* fr = row.field == "none" ? nullptr : &fields.at(row.field);
        if (fr) row.times.field_ms = fr->ms;
        if (fr && !fr->status.isOk()) {
          row.status = "field_failed";
          row.message = fr->status.toString();
          continue;
        }
        plugin::PlanRequest request;
        request.observation = &obs;
        request.field = fr ? &fr->field : nullptr;
        request.time_budget_ms = settings.time_budget_ms;
        request.seed = experiment.seed + static_cast<std::uint64_t>(frame->index);
        plugin::PlanResult result;
        const auto t0 = Clock::now();
        const core::Status ps = plugins->planner(row.planner)->plan(request, &result);
        row.times.plan_ms = msSince(t0);
        if (!ps.isOk()) {
          row.status = "failed";
          row.message = ps.toString();
          logger->warn("frame {}: {}: {}", frame->index,
                       config::Experiment::methodName(row.field, row.planner), ps.toString());
          continue;
        }
        row.status = std::string(plugin::planStatusName(result.debug.status));
        row.message = result.debug.note;
        row.path = result.path;
        if (settings.metrics_enabled) {
          const auto tm = Clock::now();
          eval::MetricParams paper = settings.metric, arc = settings.metric;
          paper.definition = eval::MetricDefinition::kPaper;
          arc.definition = eval::MetricDefinition::kArcLength;
          for (std::size_t k = 0; k < kRadiiM.size(); ++k) {
            row.paper[k] = eval::evaluateAtRadius(row.path, truth, kRadiiM[k], paper);
            row.arc_length[k] = eval::evaluateAtRadius(row.path, truth, kRadiiM[k], arc);
          }
          row.times.metrics_ms = msSince(tm);
        }
        if (draw) {
          const auto tv = Clock::now();
          viz.drawPlan(frame->sequence, frame->index, row, fr ? &fr->field : nullptr, result, obs);
          viz_ms += msSince(tv);
        }
      }
      if (draw) {
        const auto tv = Clock::now();
        viz.drawFrame(frame->sequence, frame->index, obs, truth, fields, rows);
        viz_ms += msSince(tv);
      }
    }
    const double frame_ms = msSince(t_obs) - viz_ms;
    std::string jl, cl;
    for (ResultRecord& r : rows) {
      r.times.read_ms = read_ms;
      r.times.frame_ms = frame_ms;
      jl += toJsonLine(r) + "\n";
      cl += toCsvLine(r, settings.metric.definition) + "\n";
    }
    // One write per file and frame, flushed: a kill leaves at most one partial frame.
    jsonl << jl << std::flush;
    csv << cl << std::flush;
    if (!jsonl || !csv) return core::ioError(options.out_dir.string() + ": writing results failed");
    ++summary.frames_evaluated;
    progress.update(++handled, resumed_seen);
    past.push_back(ego);
    if (past.size() > 600) past.pop_front();
  }
  progress.finish();
  jsonl.close();
  csv.close();

  auto all = readRecords(jsonl_path);
  if (!all) return all.status();
  sortRecords(&all->records);
  ORFIELD_RETURN_IF_ERROR(
      writeRecordFiles(options.out_dir, all->records, settings.metric.definition));
  summary.rows = static_cast<std::int64_t>(all->records.size());
  for (const ResultRecord& r : all->records) summary.failed_rows += r.failed() ? 1 : 0;
  if (summary.driver_errors > 0) {
    info.notes.push_back(std::to_string(summary.driver_errors) +
                         " frames could not be read by the driver (see the log)");
  }
  if (options.shard.count > 1) {
    info.notes.push_back("shard " + std::to_string(options.shard.index) + "/" +
                         std::to_string(options.shard.count) +
                         " only: merge the shards with `orfield merge`");
  }
  ORFIELD_RETURN_IF_ERROR(writeRunInfo(options.out_dir, info));
  if (options.summaries) {
    auto fused = writeSequencePictures(options.out_dir, all->records, info, settings);
    if (!fused) return fused.status();
    ORFIELD_RETURN_IF_ERROR(writeSummaries(options.out_dir, all->records, info, fused.value()));
  }
  return summary;
}

}  // namespace orfield::pipeline
