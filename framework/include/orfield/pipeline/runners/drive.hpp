// Closed-loop runner (`orfield drive`, the paper's online test): every method (field x planner
// pair) of an experiment drives every scene of its `drive:` section from each starting position
// in closed loop. Per cycle the driver's scan becomes an Observation, the method's field and plan
// are computed (the same frame stages as `ablate`), and the path goes back through
// Driver::command stamped with the time it becomes available: the simulated clock advances by
// the measured compute time x realtime_factor, and while a cycle is late the car keeps following
// its previous path. One DriveRecord per (method, scene, start) goes to drive.jsonl/drive.csv as
// soon as the drive ends; a folder that holds records resumes with the drives missing. At the end
// the report (summary.md, coverage_<scene>.png, map_<scene>.png) is written from all records.
#pragma once

#include <spdlog/logger.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "orfield/config/experiment.hpp"
#include "orfield/core/expected.hpp"
#include "orfield/export.hpp"
#include "orfield/pipeline/records/drive_record.hpp"
#include "orfield/pipeline/settings/selection.hpp"
#include "orfield/plugin/plugin_host.hpp"

namespace orfield::pipeline {

struct DriveOptions {
  std::filesystem::path out_dir;    // the run folder (created by the caller)
  std::vector<std::string> only;    // methods, as `ablate --only` (all when empty)
  std::vector<std::string> scenes;  // scene ids (all when empty)
  Shard shard;                      // the k-th drive (method-major order) belongs to shard k mod N
  std::optional<double> time_limit_s;     // overrides drive.time_limit_s (smoke runs)
  std::optional<double> realtime_factor;  // overrides drive.realtime_factor
  std::optional<int> starts;              // only the first N starts of each scene
  bool progress = true;
  bool report = true;  // write summary.md and the pictures at the end
};

struct DriveSummary {
  int drives_run = 0;      // in this invocation
  int drives_resumed = 0;  // already in the folder
  int drives_failed = 0;   // in the folder at the end (status failed)
  int records = 0;         // in the folder at the end
};

ORFIELD_API core::Expected<DriveSummary> runDrive(const config::Experiment& experiment,
                                                  plugin::PluginHost& host,
                                                  const DriveOptions& options,
                                                  const std::shared_ptr<spdlog::logger>& logger);

// The report of merged drive shards (`orfield merge`, runners/merge.hpp): the scenes and seed of
// the shards' effective `config` (config.yaml; its scene paths are absolute).
ORFIELD_API core::Status writeMergedDriveReport(const std::filesystem::path& out_dir,
                                                const std::filesystem::path& config,
                                                const std::string& name, const Pairs& pairs,
                                                const std::vector<DriveRecord>& records);

}  // namespace orfield::pipeline
