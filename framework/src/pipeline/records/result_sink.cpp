#include "orfield/pipeline/records/result_sink.hpp"

#include <map>

#include "orfield/pipeline/records/run_info.hpp"

namespace fs = std::filesystem;

namespace orfield::pipeline {

core::Expected<ResultSink> ResultSink::open(const fs::path& dir, const Pairs& pairs,
                                            eval::MetricDefinition definition,
                                            spdlog::logger& logger,
                                            const std::vector<PairConfigHash>& hashes) {
  auto lock = FolderLock::acquire(dir);
  if (!lock) return lock.status();
  ResultSink sink(std::move(lock.value()), dir, definition);
  auto existing = readRecords(dir / "metrics.jsonl");
  if (!existing) return existing.status();
  if (!existing->records.empty() || existing->dropped_lines > 0) {
    ORFIELD_RETURN_IF_ERROR(sink.checkConfig(pairs, hashes, logger));
  }
  sink.dropped_partial_lines_ = existing->dropped_lines;
  auto kept = sink.keepCompleteFrames(existing.value(), pairs);
  if (!kept) return kept.status();
  for (const ResultRecord& r : kept.value()) sink.done_.insert({r.sequence, r.frame});
  if (!existing->records.empty() || sink.dropped_partial_lines_ > 0) {
    logger.info("resuming {}: {} complete frames kept, {} rows of a partial frame dropped",
                dir.string(), sink.done_.size(),
                existing->records.size() - kept->size() + sink.dropped_partial_lines_);
  }
  ORFIELD_RETURN_IF_ERROR(writeRecordFiles(dir, kept.value(), definition));
  sink.jsonl_.open(dir / "metrics.jsonl", std::ios::app);
  sink.csv_.open(dir / "results.csv", std::ios::app);
  if (!sink.jsonl_ || !sink.csv_) return core::ioError(dir.string() + ": cannot append results");
  return sink;
}

core::Status ResultSink::checkConfig(const Pairs& pairs, const std::vector<PairConfigHash>& hashes,
                                     spdlog::logger& logger) const {
  if (hashes.empty()) return core::Status::ok();
  auto before = readRunInfo(dir_);
  if (!before || before->config_hashes.empty()) {
    logger.warn(
        "resuming {}: its run.json holds no config hashes (written by an older orfield): "
        "cannot check that the config is unchanged",
        dir_.string());
    return core::Status::ok();
  }
  if (before->pairs != pairs) return core::Status::ok();  // keepCompleteFrames names the pairs
  return checkSameConfig(before->config_hashes, hashes, pairs, (dir_ / "run.json").string(),
                         "resume with the config these rows were written with, or use a new "
                         "--out folder");
}

core::Expected<std::vector<ResultRecord>> ResultSink::keepCompleteFrames(
    const ReadRecords& existing, const Pairs& pairs) const {
  const int pair_count = static_cast<int>(pairs.size());
  std::map<std::pair<std::string, std::int64_t>, int> per_frame;
  for (const ResultRecord& r : existing.records) {
    if (r.pair >= pair_count || pairs[r.pair].first != r.field ||
        pairs[r.pair].second != r.planner) {
      return core::failedPrecondition(
          (dir_ / "metrics.jsonl").string() + " holds rows of another ablation (pair " +
          std::to_string(r.pair) + " = " + r.field + "/" + r.planner +
          "); resume with the same config and --only, or use a new --out folder");
    }
    ++per_frame[{r.sequence, r.frame}];
  }
  std::vector<ResultRecord> kept;
  for (const ResultRecord& r : existing.records) {
    if (per_frame[{r.sequence, r.frame}] == pair_count) kept.push_back(r);
  }
  sortRecords(&kept);
  return kept;
}

core::Status ResultSink::append(const std::vector<ResultRecord>& rows) {
  std::string jl, cl;
  for (const ResultRecord& r : rows) {
    jl += toJsonLine(r) + "\n";
    cl += toCsvLine(r, definition_) + "\n";
  }
  jsonl_ << jl << std::flush;
  csv_ << cl << std::flush;
  if (!jsonl_ || !csv_) return core::ioError(dir_.string() + ": writing results failed");
  return core::Status::ok();
}

core::Expected<std::vector<ResultRecord>> ResultSink::finish() {
  jsonl_.close();
  csv_.close();
  auto all = readRecords(dir_ / "metrics.jsonl");
  if (!all) return all.status();
  unreadable_at_finish_ = all->dropped_lines;
  sortRecords(&all->records);
  ORFIELD_RETURN_IF_ERROR(writeRecordFiles(dir_, all->records, definition_));
  return std::move(all->records);
}

}  // namespace orfield::pipeline
