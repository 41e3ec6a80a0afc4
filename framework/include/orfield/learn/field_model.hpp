// FieldModel: a trained DeepOrField network loaded for inference. It stacks an observation's
// input channels as its card says, runs the network (CPU, a set number of threads) and returns
// the angle offset per cell (half-turns) or the learned OrField: the initial field rotated by
// pi * delta, unit length, body frame. LibTorch stays behind this header.
#pragma once

#include <filesystem>
#include <memory>
#include <vector>

#include "orfield/core/expected.hpp"
#include "orfield/core/observation.hpp"
#include "orfield/core/or_field.hpp"
#include "orfield/export.hpp"
#include "orfield/learn/model_card.hpp"

namespace orfield::learn {

class ORFIELD_API FieldModel {
 public:
  // Reads <weights> and its card (<weights minus .pt>.json); a missing or corrupt file, or
  // weights that do not fit the card's network, is an error naming the file.
  static core::Expected<FieldModel> load(const std::filesystem::path& weights);
  FieldModel(FieldModel&&) noexcept;
  FieldModel& operator=(FieldModel&&) noexcept;
  ~FieldModel();

  const ModelCard& card() const;

  // The input tensor [C, H, W] of an observation, channels as the card says; errors name a
  // missing channel (no initial field, no distance map), a grid that is not the card's, or a
  // non-finite value with its channel and cell.
  core::Expected<std::vector<float>> inputOf(const core::Observation& obs) const;
  // delta [H, W] for an input [C, H, W] (row-major), evaluation mode, `threads` LibTorch threads.
  core::Expected<std::vector<float>> predictOffset(const std::vector<float>& input,
                                                   int threads) const;
  // The learned field on the observation's grid. A card with a `curve` rebuilds the initial
  // field and distance map from the route window with that curve first (ModelCard::curve).
  core::Expected<core::OrField> predictField(const core::Observation& obs, int threads) const;

  struct Impl;

 private:
  explicit FieldModel(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// Writes an untrained network (weights from `seed`) and its card for `geometry`: for tests and
// for checking a deployment before a model is trained.
ORFIELD_API core::Status writeUntrainedModel(const NetworkSpec& spec,
                                             const core::GridGeometry& geometry,
                                             const std::filesystem::path& weights,
                                             std::uint64_t seed);

// Trainable parameters of the network a spec describes.
ORFIELD_API long parameterCount(const NetworkSpec& spec);

// The field for an offset: angle(initial) + pi * delta per cell, unit vectors.
ORFIELD_API core::OrField applyOffset(const core::OrField& initial,
                                      const std::vector<float>& delta);

// Mean over masked cells of |wrap(delta - target)| in half-turns, computed by the training loss
// itself (for tests and reports); 0 when nothing is masked.
ORFIELD_API double wrappedL1Loss(const std::vector<float>& delta,
                                 const std::vector<float>& target_half_turns,
                                 const std::vector<float>& mask);

}  // namespace orfield::learn
