// `orfield dataset build`: training samples for the learned field from a recorded sequence
// (format in docs/fields.md, readable from C++/LibTorch without Python), whole or in shards
// (`--shard I/N`); `orfield dataset merge` joins shard folders into the whole build's folder.
#include <iostream>

#include "command.hpp"
#include "orfield/observe/dataset_builder.hpp"
#include "orfield/observe/dataset_shard.hpp"
#include "orfield/pipeline/settings/selection.hpp"

namespace orfield::cli {
namespace {

[[noreturn]] void fail(const core::Status& s) {
  std::cerr << s.message() << "\n";
  throw Exit{kExitError};
}

void printSummary(const observe::DatasetSummary& summary, const std::string& out) {
  std::cout << summary.samples << " samples (" << summary.with_route << " with a route) in " << out;
}

void setupBuild(CLI::App& dataset, GlobalOptions& options) {
  auto* build = dataset.add_subcommand("build", "Write training samples from a sequence");
  auto file = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto shard = std::make_shared<std::string>();
  build->add_option("CONFIG", *file, "YAML with dataset:, observation: and labels:")->required();
  build->add_option("--out", *out, "Output folder (sample_NNNNNN.{bin,json}, index.json)")
      ->required();
  build->add_option("--shard", *shard,
                    "Write shard I of N (every N-th frame); join with orfield dataset merge");
  build->footer(
      "Examples:\n"
      "  orfield dataset build kitti00_dataset.yaml --out /tmp/ds\n"
      "  orfield dataset build kitti00_dataset.yaml --out /tmp/ds_1 --shard 1/4\n"
      "Config:\n"
      "  dataset: {sequence: ../shared/data/kitti/sequences/00, first_frame: 0, last_frame: 5,\n"
      "            frame_step: 1, samples_per_frame: 2, seed: 0}\n"
      "  observation: {free_space: labels}      # optional, see `orfield render`\n"
      "  labels: {shift_m: 16, p_augment: 0.5}   # optional");
  build->callback([&options, file, out, shard] {
    auto logger = makeCliLogger(options);
    auto config = observe::DatasetConfig::fromFile(*file);
    if (!config) fail(config.status());
    observe::DatasetShard part;
    if (!shard->empty()) {
      auto s = pipeline::Shard::parse(*shard);
      if (!s) fail(s.status());
      part = {s->index, s->count};
    }
    auto summary = observe::buildDatasetShard(
        *config, *out, part,
        [&](std::size_t done, std::size_t total) { logger->info("frame {}/{}", done, total); });
    if (!summary) fail(summary.status());
    printSummary(*summary, *out);
    std::cout << "; labels " << summary->label_ms_per_sample << " ms/sample\n";
  });
}

void setupMerge(CLI::App& dataset) {
  auto* merge = dataset.add_subcommand("merge", "Join dataset shard folders into one");
  auto dirs = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  merge->add_option("DIRS", *dirs, "Folders written by dataset build --shard")->required();
  merge->add_option("--out", *out, "Output folder")->required();
  merge->footer(
      "Examples:\n"
      "  orfield dataset merge /tmp/ds_0 /tmp/ds_1 /tmp/ds_2 /tmp/ds_3 --out /tmp/ds");
  merge->callback([dirs, out] {
    std::vector<std::filesystem::path> folders(dirs->begin(), dirs->end());
    auto summary = observe::mergeDatasets(folders, *out);
    if (!summary) fail(summary.status());
    printSummary(*summary, *out);
    std::cout << "\n";
  });
}

void setup(CLI::App& app, GlobalOptions& options) {
  auto* dataset = app.add_subcommand("dataset", "Training data for the learned field");
  dataset->require_subcommand(1);
  dataset->footer(
      "Examples:\n"
      "  orfield dataset build kitti00_dataset.yaml --out /tmp/ds\n"
      "  orfield dataset build kitti00_dataset.yaml --out /tmp/ds_0 --shard 0/2  # and 1/2\n"
      "  orfield dataset merge /tmp/ds_0 /tmp/ds_1 --out /tmp/ds\n"
      "See `orfield dataset build --help` for the config; `orfield train` uses the samples.");
  setupBuild(*dataset, options);
  setupMerge(*dataset);
}

}  // namespace
ORFIELD_CLI_COMMAND("dataset", setup);
}  // namespace orfield::cli
