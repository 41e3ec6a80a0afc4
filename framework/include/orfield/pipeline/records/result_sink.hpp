// ResultSink: where an ablation's rows go, the record log (record_log.hpp) of ResultRecords with
// the ablation's resume rule. It locks the run folder (one writer), resumes what the folder
// already holds (every complete frame is kept, a partial frame of a killed run dropped,
// rows of another ablation or of a changed config refused: run.json's per-pair config hashes are
// compared, config_hash.hpp), appends one frame's rows at a time to metrics.jsonl and
// results.csv with one flushed write per file (a kill leaves at most one partial frame), and at
// the end rewrites both files sorted by (sequence, frame, pair).
#pragma once

#include <spdlog/logger.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "orfield/core/expected.hpp"
#include "orfield/eval/metrics.hpp"
#include "orfield/export.hpp"
#include "orfield/pipeline/records/config_hash.hpp"
#include "orfield/pipeline/records/record_log.hpp"
#include "orfield/pipeline/records/result_record.hpp"
#include "orfield/pipeline/settings/selection.hpp"

namespace orfield::pipeline {

class ORFIELD_API ResultSink {
 public:
  // `dir` exists; `definition` is the metric written to results.csv. When the folder holds rows
  // and its run.json holds config hashes, they must equal `hashes` (empty: not checked).
  static core::Expected<ResultSink> open(const std::filesystem::path& dir, const Pairs& pairs,
                                         eval::MetricDefinition definition, spdlog::logger& logger,
                                         const std::vector<PairConfigHash>& hashes = {});

  // Whether the folder already held this frame complete.
  bool done(const std::string& sequence, std::int64_t frame) const {
    return log_.done(frameUnit(sequence, frame));
  }
  std::int64_t framesResumed() const { return static_cast<std::int64_t>(log_.unitsDone()); }
  int droppedPartialLines() const { return dropped_partial_lines_; }
  // Lines of metrics.jsonl that finish() could not read back (0 unless the file was damaged).
  int unreadableLinesAtFinish() const { return unreadable_at_finish_; }

  // Appends one frame's rows (all pairs) and flushes.
  core::Status append(const std::vector<ResultRecord>& rows);
  // Closes the append streams and rewrites both files from every row, sorted; returns the rows.
  core::Expected<std::vector<ResultRecord>> finish();

 private:
  ResultSink(RecordLog<ResultRecord> log, std::filesystem::path dir)
      : log_(std::move(log)), dir_(std::move(dir)) {}
  core::Expected<std::vector<ResultRecord>> keepCompleteFrames(const ReadRecords& existing,
                                                               const Pairs& pairs) const;
  core::Status checkConfig(const Pairs& pairs, const std::vector<PairConfigHash>& hashes,
                           spdlog::logger& logger) const;

  RecordLog<ResultRecord> log_;
  std::filesystem::path dir_;
  int dropped_partial_lines_ = 0;
  int unreadable_at_finish_ = 0;
};

}  // namespace orfield::pipeline
