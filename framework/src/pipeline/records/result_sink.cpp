#include "orfield/pipeline/records/result_sink.hpp"

#include <map>

#include "orfield/pipeline/records/run_info.hpp"

namespace fs = std::filesystem;

namespace orfield::pipeline {

core::Expected<ResultSink> ResultSink::open(const fs::path& dir, const Pairs& pairs,
                                            eval::MetricDefinition definition,
                                            spdlog::logger& logger,
                                            const std::vector<PairConfigHash>& hashes) {
  auto log = RecordLog<ResultRecord>::open(dir, resultRowFormat(definition));
  if (!log) return log.status();
  ResultSink sink(std::move(log.value()), dir);
  const ReadRecords& existing = sink.log_.held();
  const bool resuming = !existing.records.empty() || existing.dropped_lines > 0;
  if (resuming) ORFIELD_RETURN_IF_ERROR(sink.checkConfig(pairs, hashes, logger));
  sink.dropped_partial_lines_ = existing.dropped_lines;
  auto kept = sink.keepCompleteFrames(existing, pairs);
  if (!kept) return kept.status();
  const std::size_t dropped = existing.records.size() - kept->size() + existing.dropped_lines;
  ORFIELD_RETURN_IF_ERROR(sink.log_.resume(std::move(kept.value())));
  if (resuming) {
    logger.info("resuming {}: {} complete frames kept, {} rows of a partial frame dropped",
                dir.string(), sink.log_.unitsDone(), dropped);
  }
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

core::Status ResultSink::append(const std::vector<ResultRecord>& rows) { return log_.append(rows); }

core::Expected<std::vector<ResultRecord>> ResultSink::finish() {
  auto all = log_.finish();
  if (!all) return all.status();
  unreadable_at_finish_ = all->dropped_lines;
  return std::move(all->records);
}

}  // namespace orfield::pipeline
