// Dataset build: training samples (docs/fields.md, "Dataset format") from a recorded sequence.
// Per frame: the partial BEV (current scan), the full free space (labels when the sequence has
// them, else geometric on the full observation), blind cells, then makeTrainingSample().
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <functional>
#include <string>

#include "orfield/core/expected.hpp"
#include "orfield/export.hpp"
#include "orfield/observe/observer.hpp"
#include "orfield/observe/training_labels.hpp"

namespace orfield::observe {

struct ORFIELD_API DatasetConfig {
  std::filesystem::path sequence;  // KITTI-layout sequence folder
  long first_frame = 0;
  long last_frame = -1;  // inclusive; -1 = the last frame with a scan
  long frame_step = 1;
  int samples_per_frame = 1;
  std::uint64_t seed = 0;
  ObserverParams observation;
  TrainingLabelParams labels;

  // Reads `dataset:` (sequence, first_frame, last_frame, frame_step, samples_per_frame, seed),
  // `observation:` and `labels:` from a config file; relative paths resolve against its folder.
  static core::Expected<DatasetConfig> fromFile(const std::filesystem::path& file);
};

// Reads a `labels:` map over the defaults (null = defaults); unknown keys and bad values are
// errors naming `origin` and the key.
ORFIELD_API core::Expected<TrainingLabelParams> labelParamsFromYaml(const YAML::Node& node,
                                                                    const std::string& origin);

// What a training sample is made from, for one frame: the partial BEV (the current scan), the
// full free space (labels when the full observation has them, else geometric) and the blind
// cells (never observed by the full observation and not free).
struct FrameTrainingInputs {
  BevGrid partial;
  Mask free;
  Mask blind;
};

// From a frame whose ground truth holds the full observation (loadSequenceFrame gives one).
ORFIELD_API core::Expected<FrameTrainingInputs> frameTrainingInputs(const core::Frame& frame,
                                                                    const ObserverParams& params);

struct DatasetSummary {
  std::size_t samples = 0;
  std::size_t with_route = 0;
  double label_ms_per_sample = 0.0;  // makeTrainingSample only (one core)
};

// Writes samples into `out` (created) plus index.json; `progress(done, total)` after each frame.
ORFIELD_API core::Expected<DatasetSummary> buildDataset(
    const DatasetConfig& config, const std::filesystem::path& out,
    const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace orfield::observe
