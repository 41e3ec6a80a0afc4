// The records of `orfield serve` (pipeline/runners/serve.hpp): one ServeCycleRecord per cycle in
// serve.jsonl (the run folder's record log, records/record_log.hpp, appended in cycle order) and
// the ServeSummary in serve_summary.json. Times are wall-clock milliseconds from the scan's
// arrival; non-finite numbers are written as JSON null.
#pragma once

#include <cstdint>
#include <string>

#include "orfield/export.hpp"
#include "orfield/pipeline/records/record_log.hpp"

namespace orfield::pipeline {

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

// serve.jsonl in the record log: written in cycle order, never read back or resumed.
ORFIELD_API RowFormat<ServeCycleRecord> serveRowFormat();

}  // namespace orfield::pipeline
