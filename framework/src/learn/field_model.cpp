#include "orfield/learn/field_model.hpp"

#include <cmath>
#include <mutex>
#include <optional>

#include "model_input.hpp"
#include "networks.hpp"
#include "orfield/observe/curve.hpp"
#include "orfield/observe/initial_field.hpp"
#include "salsanext.hpp"

namespace orfield::learn {

struct FieldModel::Impl {
  ModelCard card;
  mutable net::OrFieldNet net{nullptr};
  mutable std::mutex mutex;  // one forward at a time (the module is not re-entrant in eval)
};

FieldModel::FieldModel(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
FieldModel::FieldModel(FieldModel&&) noexcept = default;
FieldModel& FieldModel::operator=(FieldModel&&) noexcept = default;
FieldModel::~FieldModel() = default;

const ModelCard& FieldModel::card() const { return impl_->card; }

core::Expected<FieldModel> FieldModel::load(const std::filesystem::path& weights) {
  if (!std::filesystem::exists(weights)) {
    return core::notFound("model weights " + weights.string() + " do not exist");
  }
  auto card = ModelCard::read(ModelCard::cardPathFor(weights));
  if (!card) return card.status();
  if (card->network.predictsTrajectory()) {
    return core::invalidArgument("model " + weights.string() +
                                 " is an end-to-end trajectory network (trajectory_cnn), not a "
                                 "field: use it with the end_to_end planner");
  }
  auto impl = std::make_unique<Impl>();
  impl->card = *card;
  const std::string described = "network (" + card->network.architecture + ", base " +
                                std::to_string(card->network.base_channels) + ")";
  try {
    impl->net = net::OrFieldNet(card->network);
  } catch (const std::exception& e) {
    return core::parseError("model weights " + weights.string() + " cannot be read as the card's " +
                            described + ": " + net::firstLine(e.what()));
  }
  ORFIELD_RETURN_IF_ERROR(net::loadCheckedWeights(weights, *impl->net, described));
  impl->net->eval();
  return FieldModel(std::move(impl));
}

core::Expected<std::vector<float>> FieldModel::predictOffset(const std::vector<float>& input,
                                                             int threads) const {
  const ModelCard& c = impl_->card;
  const std::size_t n = static_cast<std::size_t>(c.rows) * c.cols;
  const std::size_t channels = static_cast<std::size_t>(c.network.inputChannels());
  ORFIELD_RETURN_IF_ERROR(checkForwardInput(c, input.size(), threads));
  std::lock_guard lock(impl_->mutex);
  try {
    torch::set_num_threads(threads);
    torch::NoGradGuard no_grad;
    const torch::Tensor x =
        torch::from_blob(const_cast<float*>(input.data()),
                         {1, static_cast<long>(channels), c.rows, c.cols}, torch::kFloat32);
    const torch::Tensor delta = impl_->net->forward(x).contiguous();
    const float* p = delta.data_ptr<float>();
    std::vector<float> out(p, p + n);
    for (std::size_t k = 0; k < n; ++k) {
      if (!std::isfinite(out[k]))
        return core::internalError("the network gave a non-finite output");
    }
    return out;
  } catch (const std::exception& e) {
    return core::internalError(std::string("network forward failed: ") + e.what());
  }
}

namespace {

// The observation with its initial field and distance map rebuilt from the route window with
// the card's curve (ModelCard::curve); nullopt where the card names none (the observation's own
// fields are the input) or no curve fits the window (fewer than 2 distinct points).
std::optional<core::Observation> withCardCurve(const core::Observation& obs,
                                               const ModelCard& card) {
  if (card.curve.empty()) return std::nullopt;
  observe::CurveParams params;
  params.kind = *observe::parseCurveKind(card.curve);  // checked when the card was read
  auto curve = observe::fitCurve(obs.route_window, params);
  if (!curve) return std::nullopt;
  core::Observation out = obs;
  core::OrField field(obs.geometry);
  core::Grid<float> distance(obs.geometry, 0.f);
  observe::initialFieldFromCurve(*curve, obs.geometry, {}, &field, &distance);
  out.initial_field = std::move(field);
  out.distance_map = std::move(distance);
  return out;
}

}  // namespace

core::Expected<std::vector<float>> FieldModel::inputOf(const core::Observation& obs) const {
  ORFIELD_RETURN_IF_ERROR(impl_->card.checkGrid(obs.geometry));
  const std::optional<core::Observation> rebuilt = withCardCurve(obs, impl_->card);
  return stackChannels(rebuilt ? *rebuilt : obs, impl_->card.network.channelIndices());
}

core::Expected<core::OrField> FieldModel::predictField(const core::Observation& obs,
                                                       int threads) const {
  if (!obs.initial_field) {  // a -initial model still rotates the initial field
    return core::failedPrecondition(
        "the learned field rotates the initial field; the observation has none");
  }
  const std::optional<core::Observation> rebuilt = withCardCurve(obs, impl_->card);
  const core::Observation& in = rebuilt ? *rebuilt : obs;
  ORFIELD_RETURN_IF_ERROR(impl_->card.checkGrid(in.geometry));
  auto input = stackChannels(in, impl_->card.network.channelIndices());
  if (!input) return input.status();
  auto delta = predictOffset(*input, threads);
  if (!delta) return delta.status();
  return applyOffset(*in.initial_field, *delta);
}

core::OrField applyOffset(const core::OrField& initial, const std::vector<float>& delta) {
  core::OrField out(initial.geometry());
  const Eigen::Vector2f* in = initial.vectors().data();
  Eigen::Vector2f* o = out.vectors().data();
  for (std::size_t k = 0; k < delta.size() && k < out.vectors().size(); ++k) {
    const float theta = std::atan2(in[k].y(), in[k].x()) + static_cast<float>(M_PI) * delta[k];
    o[k] = Eigen::Vector2f(std::cos(theta), std::sin(theta));
  }
  return out;
}

core::Status writeUntrainedModel(const NetworkSpec& spec, const core::GridGeometry& geometry,
                                 const std::filesystem::path& weights, std::uint64_t seed) {
  ORFIELD_RETURN_IF_ERROR(spec.validate());
  ModelCard card;
  card.network = spec;
  card.rows = geometry.rows;
  card.cols = geometry.cols;
  card.resolution_m = geometry.resolution_m;
  card.parameters = parameterCount(spec);
  card.training.command = "writeUntrainedModel (not trained)";
  if (spec.predictsTrajectory()) card.output = kTrajectoryOutput;
  try {
    torch::manual_seed(seed);
    torch::serialize::OutputArchive archive;
    net::makeNetwork(spec)->save(archive);
    archive.save_to(weights.string());
  } catch (const std::exception& e) {
    return core::ioError("cannot write " + weights.string() + ": " + e.what());
  }
  return card.write(ModelCard::cardPathFor(weights));
}

long parameterCount(const NetworkSpec& spec) {
  long n = 0;
  for (const auto& p : net::makeNetwork(spec)->parameters()) n += p.numel();
  return n;
}

double wrappedL1Loss(const std::vector<float>& delta, const std::vector<float>& target,
                     const std::vector<float>& mask) {
  const long n = static_cast<long>(delta.size());
  if (target.size() != delta.size() || mask.size() != delta.size() || n == 0) return 0.0;
  auto t = [n](const std::vector<float>& v) {
    return torch::from_blob(const_cast<float*>(v.data()), {n}, torch::kFloat32);
  };
  return net::wrappedL1(t(delta), t(target), t(mask)).item<double>();
}

}  // namespace orfield::learn
