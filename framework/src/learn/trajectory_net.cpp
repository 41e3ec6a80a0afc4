#include "trajectory_net.hpp"

namespace orfield::learn::net {

namespace {

namespace nn = torch::nn;
namespace F = torch::nn::functional;

torch::Tensor actNorm(const torch::Tensor& x) {
  return F::instance_norm(F::leaky_relu(x, F::LeakyReLUFuncOptions().negative_slope(0.01)),
                          F::InstanceNormFuncOptions().eps(1e-5));
}

constexpr int kPooledSide = 4;  // the encoder's output is pooled to 4 x 4 cells
constexpr int kHidden = 256;

}  // namespace

TrajectoryNetImpl::TrajectoryNetImpl(const NetworkSpec& spec) : spec_(spec) {
  const int in = spec.inputChannels() * spec.downsample * spec.downsample;
  const int base = spec.base_channels;
  stem_ = register_module("stem", nn::Conv2d(nn::Conv2dOptions(in, base, 3).padding(1)));
  context_ = register_module("context", nn::Sequential());
  for (int i = 0; i < spec.context_blocks; ++i) context_->push_back(ResContextBlock(base, base));
  int ch = base;
  for (int d = 0; d < spec.depth; ++d) {
    stages_.push_back(register_module("stage" + std::to_string(d),
                                      ResBlock(ch, 2 * ch, d == 0 ? 0.0 : spec.dropout, true)));
    ch *= 2;
  }
  hidden_ = register_module("hidden", nn::Linear(ch * kPooledSide * kPooledSide, kHidden));
  out_ = register_module("out", nn::Linear(kHidden, 2 * spec.waypoints));
  torch::Tensor straight = torch::zeros({1, spec.waypoints, 2});
  for (int k = 0; k < spec.waypoints; ++k) {
    straight[0][k][0] = (k + 1) * spec.waypoint_spacing_m;
  }
  straight_ = register_buffer("straight", straight);
}

torch::Tensor TrajectoryNetImpl::forward(const torch::Tensor& input) {
  torch::Tensor x = spec_.downsample > 1 ? F::pixel_unshuffle(input, spec_.downsample) : input;
  x = actNorm(stem_->forward(x));
  x = context_->forward(x);
  for (auto& stage : stages_) x = stage->forward(x).first;
  x = F::adaptive_avg_pool2d(x, F::AdaptiveAvgPool2dFuncOptions({kPooledSide, kPooledSide}));
  x = F::leaky_relu(hidden_->forward(x.flatten(1)), F::LeakyReLUFuncOptions().negative_slope(0.01));
  return straight_ + out_->forward(x).view({-1, spec_.waypoints, 2});
}

std::vector<torch::Tensor> TrajectoryNetImpl::headParameters() const { return out_->parameters(); }

std::vector<torch::Tensor> TrajectoryNetImpl::backboneParameters() const {
  std::vector<torch::Tensor> out;
  for (const auto& p : named_parameters()) {
    if (p.key().rfind("out.", 0) != 0) out.push_back(p.value());
  }
  return out;
}

torch::Tensor waypointL1(const torch::Tensor& predicted, const torch::Tensor& target,
                         const torch::Tensor& valid) {
  const torch::Tensor err = (predicted - target).abs().sum(2) * 0.5 * valid;
  return err.sum() / valid.sum().clamp_min(1.0);
}

}  // namespace orfield::learn::net
