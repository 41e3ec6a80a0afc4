#include "networks.hpp"

#include <map>

#include "salsanext.hpp"
#include "trajectory_net.hpp"

namespace orfield::learn::net {

Network makeTrainable(const NetworkSpec& spec) {
  Network n;
  if (spec.predictsTrajectory()) {
    TrajectoryNet model(spec);
    n.module = model.ptr();
    n.head = model->headParameters();
    n.backbone = model->backboneParameters();
    n.forward = [model](const torch::Tensor& x) mutable { return model->forward(x); };
  } else {
    OrFieldNet model(spec);
    n.module = model.ptr();
    n.head = model->headParameters();
    n.backbone = model->backboneParameters();
    n.forward = [model](const torch::Tensor& x) mutable { return model->forward(x); };
  }
  return n;
}

std::shared_ptr<torch::nn::Module> makeNetwork(const NetworkSpec& spec) {
  return makeTrainable(spec).module;
}

core::Status loadCheckedWeights(const std::filesystem::path& weights, torch::nn::Module& model,
                                const std::string& described) {
  std::map<std::string, std::vector<long>> expected;
  for (const auto& p : model.named_parameters()) expected[p.key()] = p.value().sizes().vec();
  try {
    torch::serialize::InputArchive archive;
    archive.load_from(weights.string());
    model.load(archive);
  } catch (const std::exception& e) {
    return core::parseError("model weights " + weights.string() + " cannot be read as the card's " +
                            described + ": " + firstLine(e.what()));
  }
  for (const auto& p : model.named_parameters()) {
    if (p.value().sizes().vec() != expected[p.key()]) {
      return core::parseError("model weights " + weights.string() + " do not fit the card's " +
                              described + ": parameter " + p.key() + " has another shape");
    }
  }
  return core::Status::ok();
}

std::string firstLine(std::string what) {
  if (const auto nl = what.find('\n'); nl != std::string::npos) what.resize(nl);
  return what;
}

}  // namespace orfield::learn::net
