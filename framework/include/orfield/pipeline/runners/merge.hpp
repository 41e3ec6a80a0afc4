// Merging ablation run folders: the shards of one run (`orfield ablate --shard I/N`) become one
// folder whose rows are exactly those of the same run done in one piece, with its summaries and
// pictures. The folders must come from the same ablation (same pairs and metric definition).
#pragma once

#include <spdlog/logger.h>

#include <filesystem>
#include <vector>

#include "orfield/core/expected.hpp"
#include "orfield/export.hpp"

namespace orfield::pipeline {

struct MergeSummary {
  std::size_t folders = 0;
  std::size_t rows = 0;
  std::size_t duplicates = 0;  // rows found in more than one folder (kept once)
};

ORFIELD_API core::Expected<MergeSummary> mergeRuns(const std::vector<std::filesystem::path>& dirs,
                                                   const std::filesystem::path& out_dir,
                                                   const std::shared_ptr<spdlog::logger>& logger);

}  // namespace orfield::pipeline
