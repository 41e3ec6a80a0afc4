// Summaries of an ablation's rows: summary.md (per sequence and per category, every metric at
// 10 m and 20 m, both metric definitions side by side, failures counted), summary.tex (the
// paper's table: rows = sequences, columns = methods, a block per metric and radius, best in
// bold) and timing.md (median ms per stage and method, and the frame cost against the sum of its
// parts), from the rows and the run's run.json description (records/run_info.hpp).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "orfield/core/expected.hpp"
#include "orfield/eval/metrics.hpp"
#include "orfield/export.hpp"
#include "orfield/pipeline/records/result_record.hpp"
#include "orfield/pipeline/records/run_info.hpp"

namespace orfield::pipeline {

ORFIELD_API core::Status writeSummaries(const std::filesystem::path& dir,
                                        const std::vector<ResultRecord>& records,
                                        const RunInfo& info,
                                        const std::string& extra_markdown = "");

}  // namespace orfield::pipeline
