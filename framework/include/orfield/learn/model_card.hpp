// ModelCard: the JSON beside a weights file (<model>.json next to <model>.pt) of a DeepOrField
// network or of the end-to-end baseline (NetworkSpec::predictsTrajectory()). It
// says what the network is (NetworkSpec), which grid and input channels it expects (cells, m),
// how inputs are normalised, and how it was trained (towns, iterations, losses, the command), so
// a field source can refuse a model that does not fit its observation before running it.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "orfield/core/expected.hpp"
#include "orfield/core/grid.hpp"
#include "orfield/export.hpp"
#include "orfield/learn/network_spec.hpp"

namespace orfield::learn {

struct ORFIELD_API TrainingRecord {
  std::vector<std::string> towns;  // TownSpec::name() of each training town
  std::string validation_town;
  long iterations = 0;
  long samples = 0;
  int batch_size = 0;
  // Losses: fields, mean wrapped L1 [half-turns]; trajectories, mean absolute waypoint
  // coordinate error [m].
  double final_train_loss = 0.0;  // over the last log window
  double final_val_loss = 0.0;    // on the validation set
  // the same loss of the input alone on the same set: the initial field itself (delta = 0), or
  // the waypoints of the OSM route window followed from its matched point
  double identity_val_loss = 0.0;
  // run.keep_best: the iteration whose weights these are (lowest validation loss); 0 = the last
  long selected_iteration = 0;
  double wall_s = 0.0;
  double samples_per_s = 0.0;
  std::string command;  // the command line that made the model
};

struct ORFIELD_API ModelCard {
  static constexpr const char* kFormat = "orfield-deeporfield-v1";
  NetworkSpec network;
  int rows = 400, cols = 400;
  double resolution_m = 0.16;
  std::string normalisation =
      "none: BEV channels in [0, 1], initial field unit (x, y body frame), distance map "
      "1 - d / (half grid side) clipped to [0, 1]";
  std::string output = "angle offset delta in half-turns, field angle = initial angle + pi delta";
  // The route curve the initial-field input was built with in training (observe::CurveKind
  // name). "" (cards before it was recorded): the observation's own initial field is used; else
  // the field source rebuilds the initial field and distance map from the observation's route
  // window with this curve, so the network sees at inference what it saw in training.
  std::string curve;
  TrainingRecord training;
  std::string framework_version;
  long parameters = 0;

  // The card's file for a weights file: same path with the extension .json.
  static std::filesystem::path cardPathFor(const std::filesystem::path& weights);
  static core::Expected<ModelCard> read(const std::filesystem::path& file);
  core::Status write(const std::filesystem::path& file) const;  // atomic
  // The observation grid must be the card's; names both.
  core::Status checkGrid(const core::GridGeometry& geometry) const;
};

}  // namespace orfield::learn
