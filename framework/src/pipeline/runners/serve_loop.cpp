// The serve loop's cycles (pipeline/runners/serve.hpp states the contract). One thread (the caller
// of run()) makes every driver call; the compute of each frame runs on the ServeWorker.
#include "orfield/pipeline/runners/serve_loop.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <vector>

#include "orfield/pipeline/stages/frame_stream.hpp"
#include "orfield/pipeline/stages/method_step.hpp"

#include "../records/numbers.hpp"
#include "../stages/elapsed.hpp"
#include "serve_worker.hpp"

namespace orfield::pipeline {

core::Status ServeLoopParams::validate() const {
  if (!std::isfinite(deadline_ms) || deadline_ms <= 0.0)
    return core::invalidArgument("deadline_ms = " + std::to_string(deadline_ms) + ": must be > 0");
  if (max_cycles < -1 || max_cycles == 0)
    return core::invalidArgument("max_cycles = " + std::to_string(max_cycles) +
                                 ": must be >= 1 (or -1: no limit)");
  if (max_consecutive_errors < 1)
    return core::invalidArgument(
        "max_consecutive_errors = " + std::to_string(max_consecutive_errors) + ": must be >= 1");
  return core::Status::ok();
}

namespace {

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
  return v[std::min(v.size() - 1, rank > 0 ? rank - 1 : 0)];
}

template <class F>
core::Status guarded(const char* call, F&& f) {
  try {
    return f();
  } catch (const std::exception& e) {
    return core::internalError(std::string("driver ") + call + " threw: " + e.what());
  } catch (...) {
    return core::internalError(std::string("driver ") + call + " threw an unknown exception");
  }
}

// A path that was sent in time: in the ego frame of the frame it was planned on.
struct GoodPath {
  core::Path path;
  core::Pose2 planned_from;  // that frame's pose (map frame)
};

// The state of the cycle in progress.
struct Cycle {
  ServeCycleRecord rec;
  std::shared_ptr<const core::Frame> frame;
  Clock::time_point arrival;
  core::Trajectory sent;  // the last command of the cycle
  bool published = false;
};

}  // namespace

struct ServeLoop::Impl {
  plugin::Driver& driver;
  ServeWorker worker;
  ServeLoopParams params;
  RecordSink sink;
  std::shared_ptr<spdlog::logger> logger;
  FrameStream stream;  // every next(): its errors, skips and failures in a row
  ServeSummary summary;
  std::vector<double> cycle_ms;
  Clock::time_point start = Clock::now();
  std::optional<GoodPath> good;                   // the path a late / failed cycle re-sends (once)
  std::optional<core::Pose2> last_pose;           // of the newest frame
  double last_stamp_s = 0.0;                      // of the newest frame, with its arrival:
  Clock::time_point last_arrival = Clock::now();  // the driver's clock now
  std::int64_t last_index = -1;
  bool have_index = false;
  bool stopped = false;          // the last command was a stop
  bool resent = false;           // the last good path was re-sent and none came since
  bool open_loop_noted = false;  // command() reported kUnimplemented (logged once)
  std::int64_t cycles = 0;

  Impl(plugin::Driver& d, CycleCompute compute, ServeLoopParams p, std::string method, RecordSink s,
       std::shared_ptr<spdlog::logger> l)
      : driver(d),
        worker(std::move(compute)),
        params(p),
        sink(std::move(s)),
        logger(std::move(l)),
        stream(d, logger, p.max_consecutive_errors) {
    summary.method = std::move(method);
    summary.deadline_ms = params.deadline_ms;
  }

  bool stopRequested() const { return params.stop && params.stop->load(); }
  Clock::duration deadline(double factor) const {
    return std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double, std::milli>(params.deadline_ms * factor));
  }

  Cycle begin(Clock::time_point arrival) {
    Cycle c;
    c.rec.cycle = cycles++;
    c.arrival = arrival;
    c.rec.sent = "none";
    return c;
  }

  // The driver's clock now: the newest frame's stamp plus the time since its arrival.
  double driverNowS() const {
    return last_stamp_s + std::chrono::duration<double>(Clock::now() - last_arrival).count();
  }

  void command(Cycle& c, core::Trajectory t, const char* what) {
    const core::Status st = guarded("command()", [&] { return driver.command(t); });
    if (c.rec.command_ms == 0.0) c.rec.command_ms = msSince(c.arrival);
    c.rec.sent = c.rec.sent == "none" ? what : c.rec.sent + "+" + what;
    c.rec.path_points = static_cast<std::int64_t>(t.poses.size());
    c.sent = std::move(t);
    if (st.code() == core::StatusCode::kUnimplemented) {  // an open-loop driver
      if (!open_loop_noted) logger->info("serve: the driver takes no commands: {}", st.message());
      open_loop_noted = true;
    } else if (!st.isOk()) {
      logger->warn("serve: command() ({}) failed: {}", what, st.toString());
      if (c.rec.error.empty()) c.rec.error = "command: " + st.toString();
    }
  }

  void sendPath(Cycle& c, const core::Path& path) {
    command(c, trajectoryOf(path, driverNowS()), "path");
    if (stopped) logger->info("serve: planning again (frame {})", c.rec.frame_index);
    stopped = false;
    resent = false;
    good = GoodPath{path, *last_pose};
    ++summary.paths;
  }

  void sendStop(Cycle& c, const std::string& reason) {
    command(c, core::Trajectory{}, "stop");
    c.rec.stop_reason = reason;
    ++summary.stops;
    good.reset();  // a stop ends the path: none is re-sent after it
    if (!stopped)
      logger->warn("serve: stop: {}", reason);
    else
      logger->debug("serve: stop: {}", reason);
    stopped = true;
  }

  // The last good path moved into the newest frame's ego frame, sent once.
  void resend(Cycle& c) {
    const core::Pose2 rel = last_pose->inverse() * good->planned_from;
    core::Path moved;
    for (const Eigen::Vector2d& p : good->path.points) moved.points.push_back(rel.transform(p));
    command(c, trajectoryOf(moved, driverNowS()), "resend");
    logger->info("serve: {}; the last good path re-sent", c.rec.error);
    good.reset();
    resent = true;
    ++summary.resends;
  }

  // A late or failed cycle: the last good path once, else a stop.
  void badCycle(Cycle& c, const std::string& what) {
    if (good) return resend(c);
    if (stopped) return sendStop(c, what);
    sendStop(c, what + (resent ? "; the cycle before was late or failed too (its last good path "
                                 "was re-sent)"
                               : "; no good path to re-send"));
  }

  void publish(Cycle& c, const CycleOutput* out) {
    plugin::CycleReport r;
    r.frame_index = c.rec.frame_index;
    r.stamp_s = c.rec.stamp_s;
    r.method = summary.method;
    if (out && out->observation) r.observation = &*out->observation;
    if (out && out->field) r.field = &*out->field;
    r.path = &c.sent;
    r.cycle_ms = c.rec.command_ms;
    r.late = c.rec.outcome == "late" || c.rec.outcome == "stalled";
    r.late_cycles = summary.late + summary.stalled;
    r.stop_reason = c.rec.stop_reason;
    r.last_error = c.rec.error;
    const core::Status st = guarded("publish()", [&] { return driver.publish(r); });
    if (!st.isOk()) logger->warn("serve: publish() failed: {}", st.toString());
    c.published = true;
  }

  void emit(Cycle& c) {
    c.rec.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
    ++summary.cycles;
    if (sink) sink(c.rec);
  }

  // A new frame: its place in the stream (dropped scans) and the clock.
  void noteFrame(Cycle& c, const std::shared_ptr<const core::Frame>& frame) {
    c.frame = frame;
    c.rec.frame_index = frame->index;
    c.rec.stamp_s = frame->stamp_s;
    if (have_index && frame->index > last_index + 1) c.rec.dropped = frame->index - last_index - 1;
    summary.dropped += c.rec.dropped;
    last_index = frame->index;
    have_index = true;
    last_pose = core::toPose2(frame->pose);
    last_stamp_s = frame->stamp_s;
    last_arrival = c.arrival;
    ++summary.frames;
  }

  void serveFrame(const std::shared_ptr<const core::Frame>& frame, Clock::time_point arrival) {
    Cycle c = begin(arrival);
    noteFrame(c, frame);
    worker.submit(frame);
    if (worker.waitUntil(arrival + deadline(1.0), params.stop)) {
      onTimely(c);
    } else if (stopRequested()) {
      c.rec.outcome = "aborted";
    } else {
      onLate(c);
    }
    c.rec.cycle_ms = msSince(arrival);
    if (c.rec.outcome != "aborted") cycle_ms.push_back(c.rec.cycle_ms);
    if (!c.published) publish(c, nullptr);
    emit(c);
  }

  void onTimely(Cycle& c) {
    double compute_ms = 0.0;
    const CycleOutput out = worker.take(&compute_ms);
    if (out.status.isOk() && out.path.size() >= 2) {
      c.rec.outcome = "path";
      sendPath(c, out.path);
    } else {
      c.rec.outcome = "failed";
      c.rec.error = out.status.isOk() ? "no path" : out.status.toString();
      ++summary.failed;
      badCycle(c, "frame " + std::to_string(c.rec.frame_index) + " failed: " + c.rec.error);
    }
    publish(c, &out);
  }

  // The deadline passed with the compute running: re-send or stop now, a stop at 2 x deadline,
  // then wait for the compute and discard its result.
  void onLate(Cycle& c) {
    c.rec.outcome = "late";
    ++summary.late;
    c.rec.error = "frame " + std::to_string(c.rec.frame_index) + " late (deadline " +
                  std::to_string(static_cast<int>(params.deadline_ms)) + " ms)";
    badCycle(c, c.rec.error);
    if (!worker.waitUntil(c.arrival + deadline(2.0), params.stop) && !stopRequested()) {
      c.rec.outcome = "stalled";
      --summary.late;
      ++summary.stalled;
      if (c.rec.stop_reason.empty())
        sendStop(c, "frame " + std::to_string(c.rec.frame_index) + ": planning still running at " +
                        std::to_string(static_cast<int>(2 * params.deadline_ms)) +
                        " ms (deadline " + std::to_string(static_cast<int>(params.deadline_ms)) +
                        " ms)");
      publish(c, nullptr);  // now: the stop is out; the observation is the worker's still
      worker.waitUntil(Clock::time_point::max(), params.stop);
    }
    if (stopRequested() && worker.busy() && !worker.waitUntil(Clock::now(), nullptr)) {
      c.rec.outcome = "aborted";
      return;
    }
    double compute_ms = 0.0;
    const CycleOutput out = worker.take(&compute_ms);  // late: never sent
    if (!c.published) publish(c, &out);
  }

  void onTimeout(const core::Status& st, Clock::time_point arrival) {
    Cycle c = begin(arrival);
    c.rec.outcome = "timeout";
    c.rec.error = st.message();
    ++summary.timeouts;
    sendStop(c, st.message());
    c.rec.cycle_ms = msSince(arrival);
    publish(c, nullptr);
    emit(c);
  }

  void onNextError(const core::Status& st, Clock::time_point arrival) {
    Cycle c = begin(arrival);
    c.rec.outcome = "failed";
    c.rec.error = "next(): " + st.toString();
    ++summary.failed;
    logger->warn("serve: {} ({} in a row)", c.rec.error, stream.failuresInRow());
    badCycle(c, c.rec.error);
    c.rec.cycle_ms = msSince(arrival);
    publish(c, nullptr);
    emit(c);
  }

  void finish(ServeEnd end, const std::string& reason) {
    Cycle c = begin(Clock::now());
    c.rec.outcome = "end";
    summary.end = end;
    summary.end_reason = reason;
    sendStop(c, reason);
    publish(c, nullptr);
    emit(c);
    summary.median_ms = median(cycle_ms, 0.0);
    summary.p95_ms = percentile(cycle_ms, 0.95);
    summary.max_ms = cycle_ms.empty() ? 0.0 : *std::max_element(cycle_ms.begin(), cycle_ms.end());
    logger->info("serve: {}", summaryLine(summary));
  }

  // One next() call (through the FrameStream) and what it leads to; false when the loop ends.
  // A frame the driver named and skipped is a failed cycle that resets the count in a row, as
  // in every runner (pipeline/stages/frame_stream.hpp).
  bool step() {
    if (params.max_cycles > 0 && cycles >= params.max_cycles) {
      finish(ServeEnd::kMaxCycles, "cycle limit reached (" + std::to_string(cycles) + ")");
      return false;
    }
    FrameStream::ReadOne read = stream.readOne();
    const auto arrival = Clock::now();
    if (stopRequested()) {
      finish(ServeEnd::kSignal, "stopped by signal");
      return false;
    }
    switch (read.kind) {
      case FrameStream::ReadKind::kFrame:
        serveFrame(read.frame, arrival);
        return true;
      case FrameStream::ReadKind::kEnd:
        finish(ServeEnd::kEndOfData, "end of data: " + read.status.message());
        return false;
      case FrameStream::ReadKind::kTimeout:
        onTimeout(read.status, arrival);
        return true;
      case FrameStream::ReadKind::kSkipped:
      case FrameStream::ReadKind::kFailed:
        onNextError(read.status, arrival);
        break;
    }
    if (!stream.gaveUp()) return true;
    finish(ServeEnd::kErrors, std::to_string(stream.failuresInRow()) +
                                  " driver errors in a row; the last: " + read.status.toString());
    return false;
  }
};

ServeLoop::ServeLoop(plugin::Driver& driver, CycleCompute compute, ServeLoopParams params,
                     std::string method, RecordSink sink, std::shared_ptr<spdlog::logger> logger)
    : impl_(std::make_unique<Impl>(driver, std::move(compute), params, std::move(method),
                                   std::move(sink), std::move(logger))) {}

ServeLoop::~ServeLoop() = default;

ServeSummary ServeLoop::run() {
  while (impl_->step()) {
    if (impl_->stopRequested()) {
      impl_->finish(ServeEnd::kSignal, "stopped by signal");
      break;
    }
  }
  return impl_->summary;
}

}  // namespace orfield::pipeline
