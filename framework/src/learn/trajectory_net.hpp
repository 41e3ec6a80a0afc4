// The end-to-end baseline's network (NetworkSpec "trajectory_cnn", En. of the paper after Xu et
// al. 2022, simplified to a CNN encoder and a regression head): observation channels on the grid
// in, K waypoints of the future path out, body frame, metres. Private to orfield_learn.
#pragma once

#include <torch/torch.h>

#include <vector>

#include "orfield/learn/network_spec.hpp"
#include "salsanext.hpp"

namespace orfield::learn::net {

// Input [N, C, H, W] -> waypoints [N, K, 2] (x forward, y left) [m]. The head adds its output to
// the straight line x_k = k * spacing, so an untrained network drives straight ahead.
class TrajectoryNetImpl : public torch::nn::Module {
 public:
  explicit TrajectoryNetImpl(const NetworkSpec& spec);
  torch::Tensor forward(const torch::Tensor& input);
  std::vector<torch::Tensor> headParameters() const;
  std::vector<torch::Tensor> backboneParameters() const;

 private:
  NetworkSpec spec_;
  torch::nn::Conv2d stem_{nullptr};
  torch::nn::Sequential context_{nullptr};
  std::vector<ResBlock> stages_;
  torch::nn::Linear hidden_{nullptr}, out_{nullptr};
  torch::Tensor straight_;  // [1, K, 2] buffer
};
TORCH_MODULE(TrajectoryNet);

// Mean over valid waypoints of (|dx| + |dy|) / 2 [m]; 0 when none is valid.
// predicted, target: [N, K, 2]; valid: [N, K] (0/1).
torch::Tensor waypointL1(const torch::Tensor& predicted, const torch::Tensor& target,
                         const torch::Tensor& valid);

}  // namespace orfield::learn::net
