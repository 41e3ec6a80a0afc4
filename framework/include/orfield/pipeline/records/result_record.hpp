// ResultRecord: one row of an ablation (sequence x frame x field x planner): its status, both
// metric definitions at 10 m and 20 m, the per-stage times, the ego pose and the planned path.
// `metrics.jsonl` holds one record per line (NaN and inf as null, read back as NaN) and is the
// run's source of truth; `results.csv` is its projection on the configured metric. Both are
// written a frame at a time, so a killed run leaves at most one partial frame, which resuming
// drops.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "orfield/core/expected.hpp"
#include "orfield/core/path.hpp"
#include "orfield/core/pose.hpp"
#include "orfield/eval/metrics.hpp"
#include "orfield/export.hpp"
#include "orfield/pipeline/records/record_log.hpp"

namespace orfield::pipeline {

inline constexpr std::array<double, 2> kRadiiM = {10.0, 20.0};

struct StageTimes {
  double observe_ms = 0.0;  // the frame's observation (shared by every pair of the frame)
  double field_ms = 0.0;    // this row's field (shared by every planner on that field)
  double plan_ms = 0.0;     // this row's planner call
  double metrics_ms = 0.0;  // this row's metrics
  double read_ms = 0.0;     // the driver's next() (scan read or simulated)
  double frame_ms = 0.0;    // the frame's processing: observation to the last metric, every
                            // pair included, pictures excluded (same on all its rows)
};

struct ORFIELD_API ResultRecord {
  std::string sequence;
  std::int64_t frame = 0;
  int pair = 0;  // index of the pair in the ablation (the row order inside a frame)
  std::string field, planner, category;
  std::string status;   // the method step's status (pipeline/stages/method_step.hpp): an ok step as
                        // its PlanStatus name, else read_failed / observe_failed / field_failed /
                        // plan_failed / empty_path (`failed`: plan_failed in older folders)
  std::string message;  // the Status or the planner's note
  std::array<eval::MetricResult, 2> paper, arc_length;  // at kRadiiM
  double ground_truth_length_m = 0.0;
  StageTimes times;
  core::Pose2 ego_in_map;
  core::Path path;  // planned, ego frame

  // A plugin returned an error (no metrics). A planner that answers OK without a path is not
  // failed: the paper scores its empty path as the ego cell.
  bool failed() const;
  // An evaluated metric is NaN or inf (left out of the summary's means and counted there).
  bool hasNonFiniteMetric() const;
  const std::array<eval::MetricResult, 2>& metrics(eval::MetricDefinition d) const {
    return d == eval::MetricDefinition::kPaper ? paper : arc_length;
  }
};

ORFIELD_API std::string toJsonLine(const ResultRecord& record);  // no trailing newline
ORFIELD_API core::Expected<ResultRecord> fromJsonLine(const std::string& line);

ORFIELD_API std::string csvHeader();
ORFIELD_API std::string toCsvLine(const ResultRecord& record, eval::MetricDefinition definition);

using ReadRecords = LogRows<ResultRecord>;
// Reads a metrics.jsonl; a missing file gives no records.
ORFIELD_API core::Expected<ReadRecords> readRecords(const std::filesystem::path& jsonl);

// Sorts by (sequence, frame, pair) and removes duplicates of that key (the first one wins).
ORFIELD_API void sortRecords(std::vector<ResultRecord>* records);

// The rows of an ablation in the record log: metrics.jsonl (the source of truth) and results.csv
// with `definition`'s metrics; a unit is one frame of one sequence; sorted as sortRecords.
ORFIELD_API RowFormat<ResultRecord> resultRowFormat(eval::MetricDefinition definition);
// The unit (resume key) of a row: its sequence and frame.
ORFIELD_API std::string frameUnit(const std::string& sequence, std::int64_t frame);

// Writes metrics.jsonl and results.csv of `records` atomically into `dir`.
ORFIELD_API core::Status writeRecordFiles(const std::filesystem::path& dir,
                                          const std::vector<ResultRecord>& records,
                                          eval::MetricDefinition definition);

}  // namespace orfield::pipeline
