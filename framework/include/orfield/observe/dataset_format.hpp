// Training-sample files (docs/fields.md, "Dataset format"): per sample <name>.bin holds raw
// little-endian float32 tensors, C order: input [6, H, W] (3 BEV, 2 initial field x/y, 1
// distance), target_angle [H, W] (rad), mask [H, W] (0/1); <name>.json names shapes and offsets.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "orfield/core/expected.hpp"
#include "orfield/export.hpp"
#include "orfield/observe/training_labels.hpp"

namespace orfield::observe {

// The target is the task's: a field sample (the learned field) fills target_angle and mask; a
// trajectory sample (the end-to-end baseline) fills the waypoint vectors instead. Only field
// samples are written to files.
struct SampleTensors {
  int rows = 0, cols = 0;
  std::vector<float> input;            // 6 * rows * cols
  std::vector<float> target_angle;     // rows * cols
  std::vector<float> mask;             // rows * cols
  std::vector<float> waypoints;        // K x 2: the driven future, body frame (x, y) [m]
  std::vector<float> waypoint_valid;   // K: 1 where the driven future reaches waypoint k
  std::vector<float> route_waypoints;  // K x 2: the OSM route window followed the same way [m]
};

ORFIELD_API SampleTensors toTensors(const TrainingSample& sample);

// Writes <dir>/<name>.bin and <dir>/<name>.json atomically (temporary names, then rename).
ORFIELD_API core::Status writeSample(const std::filesystem::path& dir, const std::string& name,
                                     const SampleTensors& tensors);

// Reads a sample back by its .json header; errors name the file and the field at fault.
ORFIELD_API core::Expected<SampleTensors> readSample(const std::filesystem::path& json_file);

}  // namespace orfield::observe
