// The network a NetworkSpec describes, as a plain module (save, load, parameters, train/eval),
// and what both kinds share for training: the head (trained at head_lr) and the rest. Private to
// orfield_learn.
#pragma once

#include <torch/torch.h>

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "orfield/core/status.hpp"

#include "orfield/learn/network_spec.hpp"

namespace orfield::learn {

inline constexpr const char* kTrajectoryOutput =
    "K waypoints (x forward, y left) [m] of the future path, body frame, at k * "
    "waypoint_spacing_m of arc length";

}  // namespace orfield::learn

namespace orfield::learn::net {

struct Network {
  std::shared_ptr<torch::nn::Module> module;
  std::vector<torch::Tensor> head, backbone;
  // input [N, C, H, W] -> the spec's output: delta [N, 1, H, W] or waypoints [N, K, 2]
  std::function<torch::Tensor(const torch::Tensor&)> forward;
};

Network makeTrainable(const NetworkSpec& spec);
std::shared_ptr<torch::nn::Module> makeNetwork(const NetworkSpec& spec);

// Loads `weights` into `model` and checks every parameter kept the shape the model was built
// with (LibTorch's load replaces each tensor whatever its shape). Errors name the file and
// `described` ("the card's <described>"), and the parameter at fault.
core::Status loadCheckedWeights(const std::filesystem::path& weights, torch::nn::Module& model,
                                const std::string& described);

// The first line of an exception's text (LibTorch's messages carry a stack trace after it).
std::string firstLine(std::string what);

}  // namespace orfield::learn::net
