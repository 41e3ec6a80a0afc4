#include "orfield/pipeline/runners/merge.hpp"

#include <yaml-cpp/yaml.h>

#include <optional>

#include "orfield/config/yaml_util.hpp"
#include "orfield/pipeline/records/drive_record.hpp"
#include "orfield/pipeline/records/folder_lock.hpp"
#include "orfield/pipeline/records/record_log.hpp"
#include "orfield/pipeline/records/result_record.hpp"
#include "orfield/pipeline/reports/run_viz.hpp"
#include "orfield/pipeline/reports/summary.hpp"
#include "orfield/pipeline/runners/drive.hpp"
#include "orfield/pipeline/settings/evaluation_settings.hpp"

namespace fs = std::filesystem;

namespace orfield::pipeline {
namespace {

// run.json of the first folder with the shards' selections merged (`missing` says what no shard
// ran); every folder must come from the same run.
core::Expected<RunInfo> mergedRunInfo(const std::vector<fs::path>& dirs, std::string* missing) {
  std::optional<RunInfo> info;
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
                                      " comes from a different ablation or drive run than " +
                                      dirs.front().string() + " (pairs or metric definition)");
    } else if (!run->config_hashes.empty() && !info->config_hashes.empty()) {
      ORFIELD_RETURN_IF_ERROR(checkSameConfig(
          info->config_hashes, run->config_hashes, info->pairs,
          "merge: " + (dirs.front() / "run.json").string() + " against " + dir.string(),
          "merge only shards of one config"));
    }
  }
  info->provenance.selection = mergeSelections(selections, missing);
  return std::move(info.value());
}

core::Status copyRouteFiles(const std::vector<fs::path>& dirs, const fs::path& out_dir) {
  for (const fs::path& dir : dirs) {
    for (const auto& entry : fs::directory_iterator(dir)) {
      const std::string name = entry.path().filename().string();
      if (name.rfind("route_", 0) == 0 && entry.path().extension() == ".csv" &&
          !fs::exists(out_dir / name)) {
        std::error_code ec;
        fs::copy_file(entry.path(), out_dir / name, ec);
        if (ec) return core::ioError(out_dir.string() + ": cannot copy " + name);
      }
    }
  }
  return core::Status::ok();
}

// The evaluation settings (fusion parameters) of the first folder's effective config, copied.
core::Expected<EvaluationSettings> evaluationSettingsOf(const fs::path& config,
                                                        const fs::path& out_dir) {
  EvaluationSettings settings;
  if (!fs::exists(config)) return settings;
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
  return settings;
}

core::Status finishAblation(const std::vector<fs::path>& dirs, const fs::path& out_dir,
                            RunInfo info, const std::string& missing, MergeSummary* summary,
                            spdlog::logger& logger) {
  auto records =
      mergeLogs(dirs, resultRowFormat(info.definition), out_dir, logger, &summary->duplicates);
  if (!records) return records.status();
  summary->rows = records->size();
  ORFIELD_RETURN_IF_ERROR(copyRouteFiles(dirs, out_dir));
  auto settings = evaluationSettingsOf(dirs.front() / "config.yaml", out_dir);
  if (!settings) return settings.status();
  info.notes.clear();
  info.notes.push_back("merged from " + std::to_string(dirs.size()) + " run folders");
  if (!missing.empty()) info.notes.push_back(missing);
  ORFIELD_RETURN_IF_ERROR(writeRunInfo(out_dir, info));
  auto fused = writeSequencePictures(out_dir, records.value(), info, settings.value());
  if (!fused) return fused.status();
  return writeSummaries(out_dir, records.value(), info, fused.value());
}

core::Status finishDrives(const std::vector<fs::path>& dirs, const fs::path& out_dir,
                          const RunInfo& info, MergeSummary* summary, spdlog::logger& logger) {
  auto records = mergeLogs(dirs, driveRowFormat(), out_dir, logger, &summary->duplicates);
  if (!records) return records.status();
  summary->rows = records->size();
  const fs::path config = dirs.front() / "config.yaml";
  std::error_code ec;
  fs::copy_file(config, out_dir / "config.yaml", fs::copy_options::overwrite_existing, ec);
  ORFIELD_RETURN_IF_ERROR(writeRunInfo(out_dir, info));
  return writeMergedDriveReport(out_dir, config, info.name, info.pairs, records.value());
}

}  // namespace

core::Expected<MergeSummary> mergeRuns(const std::vector<fs::path>& dirs, const fs::path& out_dir,
                                       const std::shared_ptr<spdlog::logger>& logger) {
  if (dirs.empty()) return core::invalidArgument("merge: no run folders given");
  // One writer: the merged folder is ours, and no shard is still being written.
  auto lock = FolderLock::acquire(out_dir);
  if (!lock) return lock.status().withContext("merge");
  ORFIELD_RETURN_IF_ERROR(checkShardsIdle(dirs, out_dir));
  std::string missing;
  auto info = mergedRunInfo(dirs, &missing);
  if (!info) return info.status();
  if (!missing.empty()) logger->warn("merge: {}", missing);
  MergeSummary summary;
  summary.folders = dirs.size();
  std::error_code ec;
  summary.drives = fs::exists(dirs.front() / driveRowFormat().log, ec);
  ORFIELD_RETURN_IF_ERROR(
      summary.drives
          ? finishDrives(dirs, out_dir, info.value(), &summary, *logger)
          : finishAblation(dirs, out_dir, std::move(info.value()), missing, &summary, *logger));
  return summary;
}

}  // namespace orfield::pipeline
