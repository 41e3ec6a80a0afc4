#include "training_batch.hpp"

#include <cstring>

#include "salsanext.hpp"
#include "trajectory_net.hpp"

namespace orfield::learn {

namespace {

torch::Tensor selectChannels(const torch::Tensor& full, const NetworkSpec& spec) {
  std::vector<long> idx;
  for (int c : spec.channelIndices()) idx.push_back(c);
  return full.index_select(1, torch::tensor(idx, torch::kLong)).contiguous();
}

torch::Tensor stack(const std::vector<observe::SampleTensors>& samples,
                    std::vector<float> observe::SampleTensors::*member,
                    const std::vector<long>& shape) {
  std::vector<long> sizes = {static_cast<long>(samples.size())};
  sizes.insert(sizes.end(), shape.begin(), shape.end());
  torch::Tensor out = torch::empty(sizes);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const std::vector<float>& v = samples[i].*member;
    std::memcpy(out[static_cast<long>(i)].data_ptr<float>(), v.data(), v.size() * sizeof(float));
  }
  return out;
}

}  // namespace

Batch toBatch(const std::vector<observe::SampleTensors>& samples, const NetworkSpec& spec) {
  const long h = samples[0].rows, w = samples[0].cols;
  const torch::Tensor full = stack(samples, &observe::SampleTensors::input, {6, h, w});
  Batch b;
  b.input = selectChannels(full, spec);
  if (spec.predictsTrajectory()) {
    const long k = spec.waypoints;
    b.target = stack(samples, &observe::SampleTensors::waypoints, {k, 2});
    b.mask = stack(samples, &observe::SampleTensors::waypoint_valid, {k});
    b.reference = stack(samples, &observe::SampleTensors::route_waypoints, {k, 2});
    return b;
  }
  const torch::Tensor angle = stack(samples, &observe::SampleTensors::target_angle, {1, h, w});
  const torch::Tensor init_angle = torch::atan2(full.narrow(1, 4, 1), full.narrow(1, 3, 1));
  b.target = net::wrapHalfTurns((angle - init_angle) / M_PI);
  b.mask = stack(samples, &observe::SampleTensors::mask, {1, h, w});
  return b;
}

torch::Tensor taskLoss(const torch::Tensor& output, const Batch& b, const NetworkSpec& spec) {
  if (spec.predictsTrajectory()) return net::waypointL1(output, b.target, b.mask);
  return net::wrappedL1(output, b.target, b.mask);
}

torch::Tensor inputLoss(const Batch& b, const NetworkSpec& spec) {
  if (spec.predictsTrajectory()) return net::waypointL1(b.reference, b.target, b.mask);
  return net::wrappedL1(torch::zeros_like(b.target), b.target, b.mask);
}

Batch randomBatch(const NetworkSpec& spec, int rows, int cols, int batch_size) {
  Batch b;
  b.input = torch::rand({batch_size, spec.inputChannels(), rows, cols});
  if (spec.predictsTrajectory()) {
    b.target = torch::rand({batch_size, spec.waypoints, 2}) * 20;
    b.mask = torch::ones({batch_size, spec.waypoints});
  } else {
    b.target = torch::rand({batch_size, 1, rows, cols}) * 2 - 1;
    b.mask = torch::ones({batch_size, 1, rows, cols});
  }
  return b;
}

}  // namespace orfield::learn
