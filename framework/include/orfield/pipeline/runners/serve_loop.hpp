// ServeLoop: the cycle machinery of `orfield serve` (pipeline/runners/serve.hpp states the contract
// with the driver: threads, next()'s errors, the watchdog, stops, signals). It is independent of
// the plugins: it reads frames from a Driver through a FrameStream (readOne), hands each to a
// CycleCompute (runServe's is the Observer and the method step) on a worker thread, sends the
// result (as trajectoryOf, pipeline/stages/method_step.hpp) or the
// watchdog's re-send / stop through Driver::command, calls Driver::publish, and gives every cycle
// to a RecordSink (serve.jsonl). Times are wall-clock milliseconds from the return of next()
// (the scan's arrival); paths are in the ego frame of their frame [m].
#pragma once

#include <spdlog/logger.h>

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "orfield/core/frame.hpp"
#include "orfield/core/observation.hpp"
#include "orfield/core/or_field.hpp"
#include "orfield/core/path.hpp"
#include "orfield/core/status.hpp"
#include "orfield/export.hpp"
#include "orfield/pipeline/stages/frame_stream.hpp"
#include "orfield/plugin/driver.hpp"

namespace orfield::pipeline {

// What the compute of one frame produced. `status` is ok when `path` holds a plan (>= 2 points);
// otherwise it names the failed stage. The observation and field are kept for publish().
struct CycleOutput {
  core::Status status;
  std::optional<core::Observation> observation;
  std::optional<core::OrField> field;
  core::Path path;
};
using CycleCompute = std::function<CycleOutput(const std::shared_ptr<const core::Frame>& frame)>;

struct ORFIELD_API ServeLoopParams {
  double deadline_ms = 100.0;    // scan arrival to command [ms], > 0
  std::int64_t max_cycles = -1;  // next() calls at most (-1: no limit)
  // next() errors in a row (not timeouts; a skipped frame resets the count) that end serve, >= 1;
  // the one definition of every runner (FrameStream).
  int max_consecutive_errors = FrameStream::kMaxConsecutiveFailures;
  const std::atomic<bool>* stop = nullptr;  // a stop request (signal), polled; null: none

  core::Status validate() const;
};

// How a serve loop ended.
enum class ServeEnd { kEndOfData, kMaxCycles, kSignal, kErrors };
ORFIELD_API const char* serveEndName(ServeEnd end);  // end_of_data, max_cycles, signal, errors

// One cycle of serve.jsonl. `outcome`: path (planned in time), late (deadline passed, result
// discarded), stalled (still running at 2 x deadline), failed (a stage or next() failed),
// timeout (next() reported kTimeout), aborted (abandoned for a stop request), end (the final
// stop). `sent`: what went to command(): path, resend, stop, resend+stop or none.
struct ServeCycleRecord {
  std::int64_t cycle = 0;         // 0, 1, ... in order
  std::int64_t frame_index = -1;  // -1: no frame (timeout, next() error, end)
  double stamp_s = 0.0;           // the frame's stamp [s]
  std::string outcome;
  std::string sent;
  double cycle_ms = 0.0;    // scan arrival to the end of the cycle's compute (or its abandonment)
  double command_ms = 0.0;  // scan arrival to the cycle's first command() [ms]
  std::int64_t path_points = 0;  // of the path sent (the re-sent one for a resend)
  std::int64_t dropped = 0;      // scans skipped before this frame (index gap)
  std::string stop_reason;       // non-empty when a stop was sent
  std::string error;             // the failure of this cycle, empty when none
  double wall_s = 0.0;           // since the loop started [s]
};

struct ServeSummary {
  ServeEnd end = ServeEnd::kEndOfData;
  std::string end_reason;  // the driver's message, the last error, "stopped by signal", ...
  std::string method;
  std::int64_t cycles = 0;  // records, the final one included
  std::int64_t frames = 0;  // cycles with a frame
  std::int64_t paths = 0, late = 0, stalled = 0, failed = 0, timeouts = 0;
  std::int64_t resends = 0, stops = 0, dropped = 0;
  double median_ms = 0.0, p95_ms = 0.0, max_ms = 0.0;  // cycle_ms over the frames' cycles
  double deadline_ms = 0.0;
};

ORFIELD_API std::string toJsonLine(const ServeCycleRecord& record);
ORFIELD_API std::string toJson(const ServeSummary& summary);
// The summary's figures in one line (the CLI and the log print it).
ORFIELD_API std::string summaryLine(const ServeSummary& summary);

using RecordSink = std::function<void(const ServeCycleRecord& record)>;

class ORFIELD_API ServeLoop {
 public:
  ServeLoop(plugin::Driver& driver, CycleCompute compute, ServeLoopParams params,
            std::string method, RecordSink sink, std::shared_ptr<spdlog::logger> logger);
  ~ServeLoop();  // waits for a compute still running
  ServeLoop(const ServeLoop&) = delete;
  ServeLoop& operator=(const ServeLoop&) = delete;

  // Serves until the end of the data, max_cycles, a stop request or max_consecutive_errors.
  ServeSummary run();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace orfield::pipeline
