#include "orfield/pipeline/runners/merge.hpp"

#include <yaml-cpp/yaml.h>

#include "orfield/config/yaml_util.hpp"
#include "orfield/pipeline/records/folder_lock.hpp"
#include "orfield/pipeline/records/result_record.hpp"
#include "orfield/pipeline/reports/run_viz.hpp"
#include "orfield/pipeline/reports/summary.hpp"
#include "orfield/pipeline/settings/evaluation_settings.hpp"

namespace fs = std::filesystem;

namespace orfield::pipeline {

core::Expected<MergeSummary> mergeRuns(const std::vector<fs::path>& dirs, const fs::path& out_dir,
                                       const std::shared_ptr<spdlog::logger>& logger) {
  if (dirs.empty()) return core::invalidArgument("merge: no run folders given");
  // One writer: the merged folder is ours, and no shard is still being written.
  auto lock = FolderLock::acquire(out_dir);
  if (!lock) return lock.status().withContext("merge");
  for (const fs::path& dir : dirs) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec) || fs::equivalent(dir, out_dir, ec)) continue;
    auto shard_lock = FolderLock::acquire(dir);  // a read-only shard cannot be locked: fine
    if (!shard_lock && shard_lock.status().code() == core::StatusCode::kFailedPrecondition)
      return shard_lock.status().withContext("merge: a shard is still running");
  }
  MergeSummary summary;
  std::optional<RunInfo> info;
  std::vector<ResultRecord> records;
  std::vector<RunSelection> selections;
  for (const fs::path& dir : dirs) {
    auto run = readRunInfo(dir);
    if (!run) return run.status();
    selections.push_back(run->provenance.selection);
    if (!info) {
      info = run.value();
    } else if (run->pairs != info->pairs || run->definition != info->definition ||
               run->metrics_enabled != info->metrics_enabled) {
      return core::failedPrecondition("merge: " + dir.string() +
                                      " comes from a different ablation than " +
                                      dirs.front().string() + " (pairs or metric definition)");
    } else if (!run->config_hashes.empty() && !info->config_hashes.empty()) {
      ORFIELD_RETURN_IF_ERROR(checkSameConfig(
          info->config_hashes, run->config_hashes, info->pairs,
          "merge: " + (dirs.front() / "run.json").string() + " against " + dir.string(),
          "merge only shards of one config"));
    }
    auto read = readRecords(dir / "metrics.jsonl");
    if (!read) return read.status();
    if (read->dropped_lines > 0) {
      logger->warn("merge: {}: {} unreadable lines dropped (an interrupted shard: resume it first)",
                   dir.string(), read->dropped_lines);
    }
    records.insert(records.end(), read->records.begin(), read->records.end());
    for (const auto& entry : fs::directory_iterator(dir)) {
      const std::string name = entry.path().filename().string();
      if (name.rfind("route_", 0) == 0 && entry.path().extension() == ".csv" &&
          !fs::exists(out_dir / name)) {
        std::error_code ec;
        fs::copy_file(entry.path(), out_dir / name, ec);
        if (ec) return core::ioError(out_dir.string() + ": cannot copy " + name);
      }
    }
    ++summary.folders;
  }
  const std::size_t before = records.size();
  sortRecords(&records);
  summary.duplicates = before - records.size();
  summary.rows = records.size();

  // The evaluation settings (fusion parameters) of the first folder's effective config.
  EvaluationSettings settings;
  const fs::path config = dirs.front() / "config.yaml";
  if (fs::exists(config)) {
    auto loaded = config::loadYamlFile(config);
    if (!loaded) return loaded.status();
    try {
      const YAML::Node& root = loaded.value();
      auto s = EvaluationSettings::fromYaml(root["evaluation"]);
      if (!s) return s.status().withContext(config.string());
      settings = s.value();
    } catch (const YAML::Exception& e) {
      return core::parseError(config.string() + ": " + e.what());
    }
    std::error_code ec;
    fs::copy_file(config, out_dir / "config.yaml", fs::copy_options::overwrite_existing, ec);
  }
  std::string missing;
  info->provenance.selection = mergeSelections(selections, &missing);
  if (!missing.empty()) logger->warn("merge: {}", missing);
  info->notes.clear();
  info->notes.push_back("merged from " + std::to_string(dirs.size()) + " run folders");
  if (!missing.empty()) info->notes.push_back(missing);
  ORFIELD_RETURN_IF_ERROR(writeRecordFiles(out_dir, records, info->definition));
  ORFIELD_RETURN_IF_ERROR(writeRunInfo(out_dir, info.value()));
  auto fused = writeSequencePictures(out_dir, records, info.value(), settings);
  if (!fused) return fused.status();
  ORFIELD_RETURN_IF_ERROR(writeSummaries(out_dir, records, info.value(), fused.value()));
  return summary;
}

}  // namespace orfield::pipeline
