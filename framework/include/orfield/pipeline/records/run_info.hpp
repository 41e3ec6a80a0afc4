// run.json: a run folder's description (name, metric definition, the pairs in table order, the
// notes of summary.md, the run's provenance and the pairs' config hashes), written by every
// runner and read back by `orfield merge`, the result sink's resume and the reports.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "orfield/core/expected.hpp"
#include "orfield/eval/metrics.hpp"
#include "orfield/export.hpp"
#include "orfield/pipeline/records/config_hash.hpp"
#include "orfield/pipeline/records/provenance.hpp"

namespace orfield::pipeline {

struct RunInfo {
  std::string name;
  eval::MetricDefinition definition = eval::MetricDefinition::kPaper;
  bool metrics_enabled = true;
  std::vector<std::pair<std::string, std::string>> pairs;  // (field id, planner id), table order
  std::vector<std::string> notes;                          // lines added to summary.md
  // The plugin libraries that ran and the source revision (empty in an older folder).
  Provenance provenance;
  std::vector<PairConfigHash> config_hashes;  // per pair (empty: a folder of an older orfield)
};

ORFIELD_API core::Status writeRunInfo(const std::filesystem::path& dir, const RunInfo& info);
ORFIELD_API core::Expected<RunInfo> readRunInfo(const std::filesystem::path& dir);

// The first files of a run folder without open-loop metrics (drive, serve): config.yaml (the
// effective experiment text) and run.json with the run's name, its pairs and one note.
ORFIELD_API core::Status writeRecordsRunFiles(
    const std::filesystem::path& dir, const std::string& name, const std::string& config_text,
    const std::vector<std::pair<std::string, std::string>>& pairs, const std::string& note);

}  // namespace orfield::pipeline
