// Summaries of an ablation's rows: summary.md (per sequence and per category, every metric at
// 10 m and 20 m, both metric definitions side by side, failures counted), summary.tex (the
// paper's table: rows = sequences, columns = methods, a block per metric and radius, best in
// bold) and timing.md (median ms per stage and method, and the frame cost against the sum of its
// parts). Also run.json, the run's description that `orfield merge` reads back, with the
// run's provenance (the plugin libraries that ran, the source revision).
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
#include "orfield/pipeline/records/result_record.hpp"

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

ORFIELD_API core::Status writeSummaries(const std::filesystem::path& dir,
                                        const std::vector<ResultRecord>& records,
                                        const RunInfo& info,
                                        const std::string& extra_markdown = "");

}  // namespace orfield::pipeline
