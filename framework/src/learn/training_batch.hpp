// A batch of training samples as tensors and the loss of each task on it, so the training loop
// (trainer.cpp) is one for both networks. Private to orfield_learn.
//   field (DeepOrField): target = delta [B, 1, H, W] in half-turns relative to the initial
//     field, mask [B, 1, H, W]; loss = wrapped L1 (method reference §4.4) [half-turns];
//   trajectory (end-to-end): target = waypoints [B, K, 2] [m], mask = valid [B, K],
//     reference = the route window's waypoints; loss = mean absolute coordinate error [m].
#pragma once

#include <torch/torch.h>

#include <vector>

#include "orfield/learn/network_spec.hpp"
#include "orfield/observe/dataset_format.hpp"

namespace orfield::learn {

struct Batch {
  torch::Tensor input, target, mask, reference;  // input [B, C, H, W]: the spec's channels
};

Batch toBatch(const std::vector<observe::SampleTensors>& samples, const NetworkSpec& spec);

// The task's loss of a network output (mean over masked cells / valid waypoints).
torch::Tensor taskLoss(const torch::Tensor& output, const Batch& batch, const NetworkSpec& spec);

// The same loss of the input alone: the initial field (delta = 0), or following the route window.
torch::Tensor inputLoss(const Batch& batch, const NetworkSpec& spec);

// Random tensors shaped like a batch of `batch_size` (for throughput measurements).
Batch randomBatch(const NetworkSpec& spec, int rows, int cols, int batch_size);

}  // namespace orfield::learn
