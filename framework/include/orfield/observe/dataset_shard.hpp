// Training data in shards: `orfield dataset build --shard I/N` writes the samples of every N-th
// frame of a dataset config, `orfield dataset merge` joins the shard folders into the folder the
// whole build writes. Each frame's random draws are seeded by (seed, frame) and each sample is
// named by its place in the whole build (frame position x samples_per_frame + sample), so the
// merged folder holds exactly the whole build's samples.
#pragma once

#include <filesystem>
#include <functional>
#include <vector>

#include "orfield/core/expected.hpp"
#include "orfield/export.hpp"
#include "orfield/observe/dataset_builder.hpp"

namespace orfield::observe {

// Shard `index` of `count`: the config's n-th frame (0-based) when n mod count == index.
struct DatasetShard {
  int index = 0;
  int count = 1;
};

// As buildDataset, for one shard (index.json lists the shard's samples and names the shard).
ORFIELD_API core::Expected<DatasetSummary> buildDatasetShard(
    const DatasetConfig& config, const std::filesystem::path& out, DatasetShard shard,
    const std::function<void(std::size_t, std::size_t)>& progress = {});

// Joins shard folders into `out` (created): their samples copied, one index.json sorted by
// name. Refuses folders of another format, sequence or grid, a sample named twice, and a sample
// file index.json lists but the folder lacks, naming the folder and the sample.
ORFIELD_API core::Expected<DatasetSummary> mergeDatasets(
    const std::vector<std::filesystem::path>& shards, const std::filesystem::path& out);

}  // namespace orfield::observe
