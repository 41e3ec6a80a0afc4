#include "orfield/learn/trajectory_model.hpp"

#include <cmath>
#include <mutex>

#include "model_input.hpp"
#include "networks.hpp"
#include "trajectory_net.hpp"

namespace orfield::learn {

struct TrajectoryModel::Impl {
  ModelCard card;
  mutable net::TrajectoryNet net{nullptr};
  mutable std::mutex mutex;  // one forward at a time
};

TrajectoryModel::TrajectoryModel(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
TrajectoryModel::TrajectoryModel(TrajectoryModel&&) noexcept = default;
TrajectoryModel& TrajectoryModel::operator=(TrajectoryModel&&) noexcept = default;
TrajectoryModel::~TrajectoryModel() = default;

const ModelCard& TrajectoryModel::card() const { return impl_->card; }

core::Expected<TrajectoryModel> TrajectoryModel::load(const std::filesystem::path& weights) {
  if (!std::filesystem::exists(weights)) {
    return core::notFound("model weights " + weights.string() + " do not exist");
  }
  auto card = ModelCard::read(ModelCard::cardPathFor(weights));
  if (!card) return card.status();
  if (!card->network.predictsTrajectory()) {
    return core::invalidArgument("model " + weights.string() + " is a field network (" +
                                 card->network.architecture +
                                 "), not an end-to-end trajectory_cnn: use it with the deep "
                                 "field source");
  }
  auto impl = std::make_unique<Impl>();
  impl->card = *card;
  try {
    impl->net = net::TrajectoryNet(card->network);
  } catch (const std::exception& e) {
    return core::internalError("cannot build the card's network: " + net::firstLine(e.what()));
  }
  ORFIELD_RETURN_IF_ERROR(net::loadCheckedWeights(weights, *impl->net, "trajectory_cnn"));
  impl->net->eval();
  return TrajectoryModel(std::move(impl));
}

core::Expected<std::vector<float>> TrajectoryModel::inputOf(const core::Observation& obs) const {
  ORFIELD_RETURN_IF_ERROR(impl_->card.checkGrid(obs.geometry));
  return stackChannels(obs, impl_->card.network.channelIndices());
}

core::Expected<std::vector<float>> TrajectoryModel::predictWaypoints(
    const std::vector<float>& input, int threads) const {
  const ModelCard& c = impl_->card;
  const std::size_t channels = static_cast<std::size_t>(c.network.inputChannels());
  ORFIELD_RETURN_IF_ERROR(checkForwardInput(c, input.size(), threads));
  std::lock_guard lock(impl_->mutex);
  try {
    torch::set_num_threads(threads);
    torch::NoGradGuard no_grad;
    const torch::Tensor x =
        torch::from_blob(const_cast<float*>(input.data()),
                         {1, static_cast<long>(channels), c.rows, c.cols}, torch::kFloat32);
    const torch::Tensor w = impl_->net->forward(x).contiguous();
    const float* p = w.data_ptr<float>();
    std::vector<float> out(p, p + 2 * c.network.waypoints);
    for (float v : out) {
      if (!std::isfinite(v)) return core::internalError("the network gave a non-finite waypoint");
    }
    return out;
  } catch (const std::exception& e) {
    return core::internalError(std::string("network forward failed: ") + net::firstLine(e.what()));
  }
}

core::Expected<core::Path> TrajectoryModel::predictPath(const core::Observation& obs,
                                                        int threads) const {
  auto input = inputOf(obs);
  if (!input) return input.status();
  auto w = predictWaypoints(*input, threads);
  if (!w) return w.status();
  core::Path path;
  path.points.emplace_back(0.0, 0.0);
  for (std::size_t k = 0; k + 1 < w->size(); k += 2) path.points.emplace_back((*w)[k], (*w)[k + 1]);
  return path;
}

}  // namespace orfield::learn
