// `orfield serve`: the online loop of one method (field source x planner) of an experiment on
// its driver (a vehicle, a replay, the simulator in closed loop). Each scan the driver delivers
// becomes a Frame (read through pipeline/stages/frame_stream.hpp, as every runner reads); the
// Observer, the method's field and its plan are computed with the same stages as `ablate`,
// `robustness` and `drive` (observe/observer.hpp, pipeline/stages/frame_stages.hpp, the method step
// of pipeline/stages/method_step.hpp), and the path goes back through Driver::command within a
// deadline, guarded by a watchdog.
//
// THE CONTRACT WITH A DRIVER (plugin/driver.hpp), as serve relies on it:
//
// Threads. Every driver call (next, command, publish, the destructor) is made from serve's one
// loop thread, never concurrently; the cycle's compute (observation, field, plan) runs on a
// worker thread that touches no driver. A driver needs no locking for serve.
//
// next(frame). May block until a scan arrives, but must return within its own message timeout:
//   * ok: a new frame. `frame->index` counts the scans the driver received, one up: a gap
//     (index > previous + 1) is counted as that many dropped scans (scans that arrived while
//     serve was busy and that the driver overwrote). `stamp_s` is the scan's time on the clock
//     command() stamps refer to; `pose` and `route` as for every driver (map frame).
//   * kTimeout with a message ("no scan for 0.5 s on /points", "pose stale for 0.6 s"): no
//     usable data for longer than the driver's timeout. serve sends a stop at once (below), logs
//     the message, publishes the cycle and calls next() again: the loop waits for data to
//     return and resumes planning with the next good frame. A timeout is not a failure: it never
//     ends serve. It is also serve's only chance to notice a stop request (Ctrl-C) while no data
//     come, so keep the timeout short (about 0.5 s).
//   * kEndOfData: no more frames; serve sends a final stop and ends normally (exit 0).
//   * any other error (a malformed cloud the driver consumed and rejected, a transform that
//     failed, an exception from next()): logged, recorded (CycleReport::last_error), a failed
//     cycle (the watchdog's rule below); serve goes on with next(). `max_consecutive_errors`
//     (default 10, FrameStream::kMaxConsecutiveFailures) such errors in a row end serve with that
//     error (exit 1) after a final stop. An error that names a new frame (the driver skipped it
//     and advanced) is a failed cycle too, but resets the count, as in every runner.
//
// command(trajectory). The plan of a frame, in the ego frame of that frame, its stamps_s all
// equal to the time the plan becomes available: the frame's stamp_s + the cycle's measured time
// (scan arrival to command). An empty trajectory is a stop (stamps_s empty). A re-sent path (the
// watchdog) is the last good path moved into the ego frame of the newest frame (by the two
// frames' poses) and stamped anew. A failed command() is logged and recorded (last_error), not
// retried.
//
// publish(report). Called once per cycle, after that cycle's command() (see CycleReport): the
// observation, field and path (the pointers are valid only during the call; null where the
// stage was not reached or its result is not available, e.g. a planner still running); method,
// cycle_ms (scan arrival to the command), late and late_cycles (since the start), stop_reason
// (set when the command was a stop) and last_error (this cycle's failure, empty when none). A
// cycle without a frame (a timeout, an error of next(), the final stop) is published with
// frame_index -1.
// A failed publish() is logged, never fatal.
//
// The watchdog. A cycle has `deadline_ms` (default 100) from the return of next() to its
// command. The loop waits for the compute with that deadline:
//   * in time and with a path (>= 2 points): the path is sent; it becomes the last good path.
//   * late (the deadline passes while the compute still runs) or failed (observation, field or
//     plan failed, no path, an error of next()): the last good path is re-sent ONCE, re-stamped,
//     at the moment the deadline passes or the failure is known, and the cycle is marked late /
//     failed. A late result that comes in afterwards is discarded, never sent.
//   * the next cycle late or failed too, or no good path to re-send: a stop (empty trajectory)
//     with the reason, logged.
//   * a compute still running at 2 x deadline: a stop at that moment (it does not wait for the
//     stalled planner to notice), and the loop keeps waiting for it; the scans that arrive
//     meanwhile stay with the driver (its newest scan is read next; the skipped ones are the
//     dropped scans above). A good cycle afterwards sends its path again.
// While stopped, every further late/failed cycle and every timeout sends a stop again (a stop
// stream is safe to repeat). The log says why at warn level when the car stops, repeated stops
// at debug level, and "planning again" when a path goes out after a stop; every stop's reason is
// in its record and CycleReport::stop_reason.
//
// Signals. The CLI turns SIGINT/SIGTERM into `stop` (an atomic flag). serve checks it after each
// next() and while it waits for the compute; it then abandons the cycle (its result is never
// sent), sends a final stop (reason "stopped by signal"), publishes it, writes the summary and
// returns; the CLI exits 130. A planner that never returns keeps the process until it does (the
// final stop has been sent by then); a second signal makes the CLI exit 130 at once. A driver
// must leave SIGINT/SIGTERM to the CLI (roscpp: ros::init with ros::init_options::
// NoSigintHandler), and a next() that blocks must return within its timeout, or the request is
// seen only when the next scan arrives.
//
// The record. The run folder gets config.yaml and run.json (as the other runners), serve.jsonl
// (the run folder's record log, pipeline/records/record_log.hpp: one JSON object per cycle,
// appended and flushed as each cycle ends; see ServeCycleRecord in
// pipeline/records/serve_record.hpp) and, at the end, serve_summary.json (ServeSummary: cycles,
// late, failed, stops, re-sends, timeouts, dropped scans, median / p95 / max cycle ms, how it
// ended).
#pragma once

#include <spdlog/logger.h>

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "orfield/config/experiment.hpp"
#include "orfield/core/expected.hpp"
#include "orfield/export.hpp"
#include "orfield/pipeline/runners/serve_loop.hpp"
#include "orfield/plugin/plugin_host.hpp"

namespace orfield::pipeline {

struct ORFIELD_API ServeOptions {
  std::filesystem::path out_dir;  // the run folder (created by the caller)
  // The served method: "field/planner", or a planner id for a field-free method. Empty: the
  // experiment must have exactly one method.
  std::string method;
  ServeLoopParams loop;  // deadline, cycle limit, error limit, stop flag

  core::Status validate() const;
};

// Creates the method's plugins and the experiment's driver, serves until the end of the data,
// loop.max_cycles, a stop request or too many errors in a row (see ServeSummary::end), and
// writes the record. An error is returned only where serve could not start (bad method, no
// driver, a plugin that failed to configure, an unwritable folder); how the loop ended is in the
// summary.
ORFIELD_API core::Expected<ServeSummary> runServe(const config::Experiment& experiment,
                                                  plugin::PluginHost& host,
                                                  const ServeOptions& options,
                                                  const std::shared_ptr<spdlog::logger>& logger);

}  // namespace orfield::pipeline
