#include "orfield/config/config_kind.hpp"

#include <algorithm>
#include <vector>

namespace orfield::config {
namespace {

bool hasAny(const YAML::Node& root, const std::vector<std::string>& keys) {
  return std::any_of(keys.begin(), keys.end(),
                     [&](const std::string& k) { return static_cast<bool>(root[k]); });
}

}  // namespace

ConfigKind configKindOf(const YAML::Node& root) {
  if (!root.IsMap()) return ConfigKind::kExperiment;
  if (hasAny(root, {"driver", "fields", "planners", "ablation"})) return ConfigKind::kExperiment;
  if (hasAny(root, {"network", "optimiser", "labels", "trajectory"}) ||
      (root["data"] && root["run"]))
    return ConfigKind::kTrain;
  if (hasAny(root, {"town", "lidar", "ego", "osm_noise", "vehicle", "interventions", "anchor"}))
    return ConfigKind::kSim;
  return ConfigKind::kExperiment;
}

const char* configKindName(ConfigKind kind) {
  switch (kind) {
    case ConfigKind::kSim:
      return "sim config";
    case ConfigKind::kTrain:
      return "training config";
    case ConfigKind::kExperiment:
      break;
  }
  return "experiment";
}

std::string commandFor(ConfigKind kind, const std::string& file) {
  switch (kind) {
    case ConfigKind::kSim:
      return "orfield simulate " + file + " --out DIR (or an experiment's driver: {plugin: sim, " +
             "config: " + file + "})";
    case ConfigKind::kTrain:
      return "orfield train " + file;
    case ConfigKind::kExperiment:
      break;
  }
  return "orfield ablate " + file;
}

}  // namespace orfield::config
