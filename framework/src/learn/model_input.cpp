#include "model_input.hpp"

#include <cmath>
#include <string>

namespace orfield::learn {

namespace {

constexpr const char* kChannelNames[] = {"BEV intensity",   "BEV height",      "BEV density",
                                         "initial field x", "initial field y", "distance map"};

core::Status checkChannels(const core::Observation& obs, const std::vector<int>& channels) {
  const std::size_t n = obs.geometry.cellCount();
  if (obs.bev.size() != n) return core::invalidArgument("the observation has no BEV");
  for (int ch : channels) {
    if (ch < 0 || ch > 5) return core::invalidArgument("channel " + std::to_string(ch));
    if ((ch == 3 || ch == 4) && (!obs.initial_field || obs.initial_field->vectors().size() != n))
      return core::failedPrecondition(
          "the model reads the initial field; the observation has none");
    if (ch == 5 && (!obs.distance_map || obs.distance_map->size() != n))
      return core::failedPrecondition("the model reads the distance map; the observation has none");
  }
  return core::Status::ok();
}

}  // namespace

core::Expected<std::vector<float>> stackChannels(const core::Observation& obs,
                                                 const std::vector<int>& channels) {
  ORFIELD_RETURN_IF_ERROR(checkChannels(obs, channels));
  const std::size_t n = obs.geometry.cellCount();
  std::vector<float> in;
  in.reserve(channels.size() * n);
  for (int ch : channels) {
    for (std::size_t k = 0; k < n; ++k) {
      const float v = ch < 3    ? obs.bev.data()[k][ch]
                      : ch == 3 ? obs.initial_field->vectors().data()[k].x()
                      : ch == 4 ? obs.initial_field->vectors().data()[k].y()
                                : obs.distance_map->data()[k];
      if (!std::isfinite(v)) {
        return core::invalidArgument(std::string("non-finite ") + kChannelNames[ch] + " at cell (" +
                                     std::to_string(k / obs.geometry.cols) + ", " +
                                     std::to_string(k % obs.geometry.cols) + ")");
      }
      in.push_back(v);
    }
  }
  return in;
}

core::Status checkForwardInput(const ModelCard& c, std::size_t values, int threads) {
  const std::size_t channels = static_cast<std::size_t>(c.network.inputChannels());
  if (values != channels * static_cast<std::size_t>(c.rows) * c.cols) {
    return core::invalidArgument("input has " + std::to_string(values) +
                                 " values, the model expects " + std::to_string(channels) + " x " +
                                 std::to_string(c.rows) + " x " + std::to_string(c.cols));
  }
  if (threads < 1 || threads > 64)
    return core::invalidArgument("threads = " + std::to_string(threads) + " must be in [1, 64]");
  return core::Status::ok();
}

}  // namespace orfield::learn
