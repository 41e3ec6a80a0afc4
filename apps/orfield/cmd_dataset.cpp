// `orfield dataset build`: training samples for the learned field from a recorded sequence
// (format in docs/fields.md, readable from C++/LibTorch without Python).
#include <iostream>

#include "command.hpp"
#include "orfield/observe/dataset_builder.hpp"

namespace orfield::cli {
namespace {

void setup(CLI::App& app, GlobalOptions& options) {
  auto* dataset = app.add_subcommand("dataset", "Training data for the learned field");
  dataset->require_subcommand(1);
  dataset->footer(
      "Examples:\n"
      "  orfield dataset build kitti00_dataset.yaml --out /tmp/ds\n"
      "See `orfield dataset build --help` for the config; `orfield train` uses the samples.");
  auto* build = dataset->add_subcommand("build", "Write training samples from a sequence");
  auto file = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  build->add_option("CONFIG", *file, "YAML with dataset:, observation: and labels:")->required();
  build->add_option("--out", *out, "Output folder (sample_NNNNNN.{bin,json}, index.json)")
      ->required();
  build->footer(
      "Examples:\n"
      "  orfield dataset build kitti00_dataset.yaml --out /tmp/ds\n"
      "Config:\n"
      "  dataset: {sequence: ../shared/data/kitti/sequences/00, first_frame: 0, last_frame: 5,\n"
      "            frame_step: 1, samples_per_frame: 2, seed: 0}\n"
      "  observation: {free_space: labels}      # optional, see `orfield render`\n"
      "  labels: {shift_m: 16, p_augment: 0.5}   # optional");
  build->callback([&options, file, out] {
    auto logger = makeCliLogger(options);
    auto config = observe::DatasetConfig::fromFile(*file);
    if (!config) {
      std::cerr << config.status().message() << "\n";
      throw Exit{1};
    }
    auto summary = observe::buildDataset(*config, *out, [&](std::size_t done, std::size_t total) {
      logger->info("frame {}/{}", done, total);
    });
    if (!summary) {
      std::cerr << summary.status().message() << "\n";
      throw Exit{1};
    }
    std::cout << summary->samples << " samples (" << summary->with_route << " with a route) in "
              << *out << "; labels " << summary->label_ms_per_sample << " ms/sample\n";
  });
}

}  // namespace
ORFIELD_CLI_COMMAND("dataset", setup);
}  // namespace orfield::cli
