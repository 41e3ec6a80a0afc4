#include "networks.hpp"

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

}  // namespace orfield::learn::net
