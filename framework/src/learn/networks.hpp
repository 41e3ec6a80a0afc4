// The network a NetworkSpec describes, as a plain module (save, load, parameters, train/eval),
// and what both kinds share for training: the head (trained at head_lr) and the rest. Private to
// orfield_learn.
#pragma once

#include <torch/torch.h>

#include <functional>
#include <memory>
#include <vector>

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

}  // namespace orfield::learn::net
