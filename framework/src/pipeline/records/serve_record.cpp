// serve.jsonl's cycle records and serve_summary.json of `orfield serve`. Non-finite numbers are
// written as JSON null.
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "orfield/pipeline/records/serve_record.hpp"

namespace orfield::pipeline {
namespace {

using nlohmann::json;

// Milliseconds to the microsecond: finer than any clock the loop reads.
json msJson(double v) { return std::isfinite(v) ? json(std::round(v * 1000.0) / 1000.0) : json(); }

}  // namespace

const char* serveEndName(ServeEnd end) {
  switch (end) {
    case ServeEnd::kEndOfData:
      return "end_of_data";
    case ServeEnd::kMaxCycles:
      return "max_cycles";
    case ServeEnd::kSignal:
      return "signal";
    case ServeEnd::kErrors:
      return "errors";
  }
  return "unknown";
}

std::string toJsonLine(const ServeCycleRecord& r) {
  const json j{{"cycle", r.cycle},
               {"frame", r.frame_index},
               {"stamp_s", msJson(r.stamp_s)},
               {"outcome", r.outcome},
               {"sent", r.sent},
               {"cycle_ms", msJson(r.cycle_ms)},
               {"command_ms", msJson(r.command_ms)},
               {"path_points", r.path_points},
               {"dropped", r.dropped},
               {"stop_reason", r.stop_reason},
               {"error", r.error},
               {"wall_s", msJson(r.wall_s)}};
  return j.dump();
}

RowFormat<ServeCycleRecord> serveRowFormat() {
  RowFormat<ServeCycleRecord> f;
  f.log = "serve.jsonl";
  f.line = [](const ServeCycleRecord& r) { return toJsonLine(r); };
  return f;
}

std::string toJson(const ServeSummary& s) {
  const json j{
      {"method", s.method},
      {"end", serveEndName(s.end)},
      {"end_reason", s.end_reason},
      {"deadline_ms", msJson(s.deadline_ms)},
      {"cycles", s.cycles},
      {"frames", s.frames},
      {"paths", s.paths},
      {"late", s.late},
      {"stalled", s.stalled},
      {"failed", s.failed},
      {"timeouts", s.timeouts},
      {"resends", s.resends},
      {"stops", s.stops},
      {"dropped", s.dropped},
      {"cycle_ms",
       {{"median", msJson(s.median_ms)}, {"p95", msJson(s.p95_ms)}, {"max", msJson(s.max_ms)}}}};
  return j.dump(2) + "\n";
}

std::string summaryLine(const ServeSummary& s) {
  char buf[512];
  std::snprintf(buf, sizeof(buf),
                "%s: %lld cycles (%lld frames): %lld paths, %lld late, %lld stalled, %lld failed, "
                "%lld timeouts, %lld re-sends, %lld stops, %lld dropped scans; cycle ms median "
                "%.1f, p95 %.1f, max %.1f (deadline %.0f); ended: %s (%s)",
                s.method.c_str(), static_cast<long long>(s.cycles),
                static_cast<long long>(s.frames), static_cast<long long>(s.paths),
                static_cast<long long>(s.late), static_cast<long long>(s.stalled),
                static_cast<long long>(s.failed), static_cast<long long>(s.timeouts),
                static_cast<long long>(s.resends), static_cast<long long>(s.stops),
                static_cast<long long>(s.dropped), s.median_ms, s.p95_ms, s.max_ms, s.deadline_ms,
                serveEndName(s.end), s.end_reason.c_str());
  return buf;
}

}  // namespace orfield::pipeline
