// ServeLoop: the cycle machinery of `orfield serve` (pipeline/runners/serve.hpp states the contract
// with the driver: threads, next()'s errors, the watchdog, stops, signals). It is independent of
// the plugins: it reads frames from a Driver through a FrameStream (readOne), hands each to a
// CycleCompute (runServe's is the Observer and the method step) on a worker thread, sends the
// result (as trajectoryOf, pipeline/stages/method_step.hpp) or the
// watchdog's re-send / stop through Driver::command, calls Driver::publish, and gives every cycle
// to a RecordSink (serve.jsonl; the records are records/serve_record.hpp). Times are wall-clock
// milliseconds from the return of next() (the scan's arrival); paths are in the ego frame of their
// frame [m].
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
#include "orfield/pipeline/records/serve_record.hpp"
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
