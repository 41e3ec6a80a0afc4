// SalsaNext with instance norm (method reference §4.2), generalised by NetworkSpec: the paper's
// network at downsample 1 / depth 4, and the lean variant on a coarser internal grid (pixel
// unshuffle in, bilinear upsampling of the one-channel output back to the input grid).
// Private to orfield_learn: the only header that includes LibTorch.
#pragma once

#include <torch/torch.h>

#include <vector>

#include "orfield/learn/network_spec.hpp"

namespace orfield::learn::net {

// s = LReLU(conv1x1(x)); a = IN(LReLU(conv3x3(s))); b = IN(LReLU(conv3x3 d2(a))); s + b.
class ResContextBlockImpl : public torch::nn::Module {
 public:
  ResContextBlockImpl(int in, int out);
  torch::Tensor forward(const torch::Tensor& x);

 private:
  torch::nn::Conv2d shortcut_{nullptr}, conv1_{nullptr}, conv2_{nullptr};
};
TORCH_MODULE(ResContextBlock);

// Three dilated convs concatenated and fused by a 1x1 conv, plus a 1x1 shortcut; optionally
// followed by Dropout2d and a 3x3/2 average pool. forward() returns {pooled, skip}.
class ResBlockImpl : public torch::nn::Module {
 public:
  ResBlockImpl(int in, int out, double dropout, bool pool);
  std::pair<torch::Tensor, torch::Tensor> forward(const torch::Tensor& x);

 private:
  torch::nn::Conv2d shortcut_{nullptr}, conv1_{nullptr}, conv2_{nullptr}, conv3_{nullptr},
      fuse_{nullptr};
  torch::nn::Dropout2d dropout_{nullptr};
  bool pool_;
};
TORCH_MODULE(ResBlock);

// Pixel shuffle x2 of the input (in/4 channels), concatenation with the skip, three dilated
// convs fused by a 1x1 conv.
class UpBlockImpl : public torch::nn::Module {
 public:
  UpBlockImpl(int in, int skip, int out, double dropout);
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& skip);

 private:
  torch::nn::Conv2d conv1_{nullptr}, conv2_{nullptr}, conv3_{nullptr}, fuse_{nullptr};
  torch::nn::Dropout2d dropout_{nullptr};
  bool use_dropout_;
};
TORCH_MODULE(UpBlock);

// Input [N, C, H, W] on the observation grid -> angle offset [N, 1, H, W] in half-turns.
class OrFieldNetImpl : public torch::nn::Module {
 public:
  explicit OrFieldNetImpl(const NetworkSpec& spec);
  torch::Tensor forward(const torch::Tensor& input);
  // The head's parameters (trained at a tenth of the backbone's learning rate).
  std::vector<torch::Tensor> headParameters() const;
  std::vector<torch::Tensor> backboneParameters() const;

 private:
  NetworkSpec spec_;
  torch::nn::Sequential context_{nullptr};
  std::vector<ResBlock> encoder_;
  ResBlock bottleneck_{nullptr};
  std::vector<UpBlock> decoder_;  // deepest first
  torch::nn::Conv2d head_{nullptr};
};
TORCH_MODULE(OrFieldNet);

// Wrapped difference in half-turns: x - 2 round(x / 2), in [-1, 1].
torch::Tensor wrapHalfTurns(const torch::Tensor& x);

// Mean over masked cells of |wrap(delta - target)| (method reference §4.4); 0 when no cell is
// masked. delta, target, mask: [N, 1, H, W] (or any equal shapes).
torch::Tensor wrappedL1(const torch::Tensor& delta, const torch::Tensor& target,
                        const torch::Tensor& mask);

}  // namespace orfield::learn::net
