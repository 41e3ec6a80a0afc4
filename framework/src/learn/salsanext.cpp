#include "salsanext.hpp"

#include <algorithm>

namespace orfield::learn::net {

namespace {

namespace nn = torch::nn;
namespace F = torch::nn::functional;

nn::Conv2d conv(int in, int out, int kernel, int dilation = 1, int padding = -1) {
  if (padding < 0) padding = dilation * (kernel - 1) / 2;
  return nn::Conv2d(nn::Conv2dOptions(in, out, kernel).padding(padding).dilation(dilation));
}

// SalsaNext's "activation, then normalisation": IN(LReLU(x)), instance norm without affine.
torch::Tensor actNorm(const torch::Tensor& x) {
  return F::instance_norm(F::leaky_relu(x, F::LeakyReLUFuncOptions().negative_slope(0.01)),
                          F::InstanceNormFuncOptions().eps(1e-5));
}

torch::Tensor act(const torch::Tensor& x) {
  return F::leaky_relu(x, F::LeakyReLUFuncOptions().negative_slope(0.01));
}

}  // namespace

ResContextBlockImpl::ResContextBlockImpl(int in, int out)
    : shortcut_(register_module("shortcut", conv(in, out, 1))),
      conv1_(register_module("conv1", conv(out, out, 3))),
      conv2_(register_module("conv2", conv(out, out, 3, 2))) {}

torch::Tensor ResContextBlockImpl::forward(const torch::Tensor& x) {
  const torch::Tensor s = act(shortcut_->forward(x));
  const torch::Tensor a = actNorm(conv1_->forward(s));
  return s + actNorm(conv2_->forward(a));
}

ResBlockImpl::ResBlockImpl(int in, int out, double dropout, bool pool)
    : shortcut_(register_module("shortcut", conv(in, out, 1))),
      conv1_(register_module("conv1", conv(in, out, 3))),
      conv2_(register_module("conv2", conv(out, out, 3, 2))),
      conv3_(register_module("conv3", conv(out, out, 2, 2, 1))),
      fuse_(register_module("fuse", conv(3 * out, out, 1))),
      dropout_(register_module("dropout", nn::Dropout2d(nn::Dropout2dOptions(dropout)))),
      pool_(pool) {}

std::pair<torch::Tensor, torch::Tensor> ResBlockImpl::forward(const torch::Tensor& x) {
  const torch::Tensor s = act(shortcut_->forward(x));
  const torch::Tensor a1 = actNorm(conv1_->forward(x));
  const torch::Tensor a2 = actNorm(conv2_->forward(a1));
  const torch::Tensor a3 = actNorm(conv3_->forward(a2));
  const torch::Tensor r = actNorm(fuse_->forward(torch::cat({a1, a2, a3}, 1))) + s;
  if (!pool_) return {dropout_->forward(r), r};
  const torch::Tensor down =
      F::avg_pool2d(dropout_->forward(r), F::AvgPool2dFuncOptions(3).stride(2).padding(1));
  return {down, r};
}

UpBlockImpl::UpBlockImpl(int in, int skip, int out, double dropout)
    : conv1_(register_module("conv1", conv(in / 4 + skip, out, 3))),
      conv2_(register_module("conv2", conv(out, out, 3, 2))),
      conv3_(register_module("conv3", conv(out, out, 2, 2, 1))),
      fuse_(register_module("fuse", conv(3 * out, out, 1))),
      dropout_(register_module("dropout", nn::Dropout2d(nn::Dropout2dOptions(dropout)))),
      use_dropout_(dropout > 0.0) {}

torch::Tensor UpBlockImpl::forward(const torch::Tensor& x, const torch::Tensor& skip) {
  torch::Tensor u = F::pixel_shuffle(x, F::PixelShuffleFuncOptions(2));
  if (use_dropout_) u = dropout_->forward(u);
  torch::Tensor c = torch::cat({u, skip}, 1);
  if (use_dropout_) c = dropout_->forward(c);
  const torch::Tensor e1 = actNorm(conv1_->forward(c));
  const torch::Tensor e2 = actNorm(conv2_->forward(e1));
  const torch::Tensor e3 = actNorm(conv3_->forward(e2));
  torch::Tensor out = actNorm(fuse_->forward(torch::cat({e1, e2, e3}, 1)));
  if (use_dropout_) out = dropout_->forward(out);
  return out;
}

// Channels: encoder level k (0 = context) has min(2^k b, 8b); decoder level k outputs
// min(channels(k - 1), 4b) (the paper: 32 | 64 128 256 256 | 256 | 128 128 64 32).
OrFieldNetImpl::OrFieldNetImpl(const NetworkSpec& spec) : spec_(spec) {
  const int b = spec.base_channels;
  const auto enc = [b](int k) { return std::min(b << k, 8 * b); };
  const int in = spec.inputChannels() * spec.downsample * spec.downsample;
  context_ = register_module("context", nn::Sequential());
  for (int i = 0; i < spec.context_blocks; ++i) {
    context_->push_back(ResContextBlock(i == 0 ? in : b, b));
  }
  for (int k = 1; k <= spec.depth; ++k) {
    const double p = k >= 2 ? spec.dropout : 0.0;
    encoder_.push_back(
        register_module("enc" + std::to_string(k), ResBlock(enc(k - 1), enc(k), p, true)));
  }
  bottleneck_ = register_module("bottleneck",
                                ResBlock(enc(spec.depth), enc(spec.depth), spec.dropout, false));
  int from = enc(spec.depth);
  for (int k = spec.depth; k >= 1; --k) {
    const int out = std::min(enc(k - 1), 4 * b);
    const double p = k >= 2 ? spec.dropout : 0.0;
    decoder_.push_back(register_module("dec" + std::to_string(k), UpBlock(from, enc(k), out, p)));
    from = out;
  }
  head_ = register_module("head", conv(b, 1, 1));
}

torch::Tensor OrFieldNetImpl::forward(const torch::Tensor& input) {
  torch::Tensor x = input;
  if (spec_.downsample > 1) {
    x = F::pixel_unshuffle(x, F::PixelUnshuffleFuncOptions(spec_.downsample));
  }
  x = context_->forward(x);
  std::vector<torch::Tensor> skips;
  for (auto& block : encoder_) {
    auto [down, skip] = block->forward(x);
    skips.push_back(skip);
    x = down;
  }
  x = bottleneck_->forward(x).first;
  for (std::size_t i = 0; i < decoder_.size(); ++i) {
    x = decoder_[i]->forward(x, skips[skips.size() - 1 - i]);
  }
  torch::Tensor delta = head_->forward(x);
  if (spec_.downsample > 1) {
    delta = F::interpolate(delta, F::InterpolateFuncOptions()
                                      .size(std::vector<int64_t>{input.size(2), input.size(3)})
                                      .mode(torch::kBilinear)
                                      .align_corners(false));
  }
  return delta;
}

std::vector<torch::Tensor> OrFieldNetImpl::headParameters() const { return head_->parameters(); }

std::vector<torch::Tensor> OrFieldNetImpl::backboneParameters() const {
  std::vector<torch::Tensor> out;
  for (const auto& item : named_parameters()) {
    if (item.key().rfind("head.", 0) != 0) out.push_back(item.value());
  }
  return out;
}

torch::Tensor wrapHalfTurns(const torch::Tensor& x) { return x - 2.0 * torch::round(x / 2.0); }

torch::Tensor wrappedL1(const torch::Tensor& delta, const torch::Tensor& target,
                        const torch::Tensor& mask) {
  const torch::Tensor err = wrapHalfTurns(delta - target).abs() * mask;
  return err.sum() / mask.sum().clamp_min(1.0);
}

}  // namespace orfield::learn::net
