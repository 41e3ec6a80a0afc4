// Merging run folders (`orfield merge`): the shards of one run (`orfield ablate --shard I/N` or
// `orfield drive --shard I/N`) become one folder whose rows are exactly those of the same run done
// in one piece, with its summaries and pictures. One merge for both kinds: the folders' record
// logs (records/record_log.hpp, mergeLogs) joined and sorted, run.json with the merged selection,
// then the kind's report. The folders must come from the same run (same pairs and metric
// definition, equal config hashes where run.json holds them); a shard still being written is
// refused. A folder holding drive.jsonl is a drive run.
#pragma once

#include <spdlog/logger.h>

#include <filesystem>
#include <vector>

#include "orfield/core/expected.hpp"
#include "orfield/export.hpp"

namespace orfield::pipeline {

struct MergeSummary {
  bool drives = false;  // the folders are drive runs (drive.jsonl), else ablations
  std::size_t folders = 0;
  std::size_t rows = 0;
  std::size_t duplicates = 0;  // rows found in more than one folder (kept once)
};

ORFIELD_API core::Expected<MergeSummary> mergeRuns(const std::vector<std::filesystem::path>& dirs,
                                                   const std::filesystem::path& out_dir,
                                                   const std::shared_ptr<spdlog::logger>& logger);

}  // namespace orfield::pipeline
