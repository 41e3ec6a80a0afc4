// TrajectoryModel: a trained end-to-end baseline network (En., NetworkSpec "trajectory_cnn")
// loaded for inference. It stacks an observation's channels as its card says and predicts the
// future path directly: K waypoints, ego (body) frame, metres, the ego origin first. LibTorch
// stays behind this header.
#pragma once

#include <filesystem>
#include <memory>
#include <vector>

#include "orfield/core/expected.hpp"
#include "orfield/core/observation.hpp"
#include "orfield/core/path.hpp"
#include "orfield/export.hpp"
#include "orfield/learn/model_card.hpp"

namespace orfield::learn {

class ORFIELD_API TrajectoryModel {
 public:
  // Reads <weights> and its card; a missing or corrupt file, a card that is not a
  // trajectory_cnn, or weights that do not fit the card's network is an error naming the file.
  static core::Expected<TrajectoryModel> load(const std::filesystem::path& weights);
  TrajectoryModel(TrajectoryModel&&) noexcept;
  TrajectoryModel& operator=(TrajectoryModel&&) noexcept;
  ~TrajectoryModel();

  const ModelCard& card() const;

  // Input [C, H, W] of an observation (see FieldModel::inputOf for the errors).
  core::Expected<std::vector<float>> inputOf(const core::Observation& obs) const;
  // Waypoints [K x 2] (x, y) for an input, evaluation mode, `threads` LibTorch threads.
  core::Expected<std::vector<float>> predictWaypoints(const std::vector<float>& input,
                                                      int threads) const;
  // The predicted path: the ego origin, then the K waypoints [m].
  core::Expected<core::Path> predictPath(const core::Observation& obs, int threads) const;

  struct Impl;

 private:
  explicit TrajectoryModel(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace orfield::learn
