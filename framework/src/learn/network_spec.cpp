#include "orfield/learn/network_spec.hpp"

#include <algorithm>

#include "orfield/config/yaml_read.hpp"

namespace orfield::learn {

namespace {

core::Status rangeError(const std::string& key, double value, const std::string& allowed) {
  return core::invalidArgument("network." + key + " = " + std::to_string(value) + " must be " +
                               allowed);
}

core::Status readInputs(const YAML::Node& node, std::vector<InputGroup>* out) {
  const std::vector<InputGroup> all = {InputGroup::kBev, InputGroup::kInitial,
                                       InputGroup::kDistance};
  if (node.IsScalar()) {  // shorthands of the paper's input ablation
    const std::string s = node.as<std::string>();
    if (s == "full")
      *out = all;
    else if (s == "-distance")
      *out = {InputGroup::kBev, InputGroup::kInitial};
    else if (s == "-initial")
      *out = {InputGroup::kBev, InputGroup::kDistance};
    else
      return core::invalidArgument("network.inputs = '" + s +
                                   "' must be a list of bev|initial|distance or one of full, "
                                   "-distance, -initial");
    return core::Status::ok();
  }
  if (!node.IsSequence()) return core::invalidArgument("network.inputs must be a list");
  out->clear();
  for (const auto& item : node) {
    auto g = parseInputGroup(item.as<std::string>());
    if (!g) return g.status().withContext("network.inputs");
    out->push_back(*g);
  }
  return core::Status::ok();
}

}  // namespace

std::string inputGroupName(InputGroup group) {
  switch (group) {
    case InputGroup::kBev:
      return "bev";
    case InputGroup::kInitial:
      return "initial";
    case InputGroup::kDistance:
      return "distance";
  }
  return "?";
}

core::Expected<InputGroup> parseInputGroup(const std::string& name) {
  if (name == "bev") return InputGroup::kBev;
  if (name == "initial") return InputGroup::kInitial;
  if (name == "distance") return InputGroup::kDistance;
  return core::invalidArgument("'" + name + "' is not an input group (bev, initial, distance)");
}

NetworkSpec NetworkSpec::paper() {
  NetworkSpec s;
  s.architecture = "salsanext";
  s.base_channels = 32;
  s.downsample = 1;
  s.depth = 4;
  s.context_blocks = 3;
  return s;
}

NetworkSpec NetworkSpec::lean() { return NetworkSpec{}; }

NetworkSpec NetworkSpec::trajectory() {
  NetworkSpec s;
  s.architecture = "trajectory_cnn";
  s.base_channels = 16;
  s.downsample = 8;
  s.depth = 3;
  s.context_blocks = 1;
  s.dropout = 0.1;
  return s;
}

core::Status NetworkSpec::validate() const {
  if (architecture != "salsanext" && architecture != "salsanext_lean" &&
      architecture != "trajectory_cnn") {
    return core::invalidArgument("network.architecture = '" + architecture +
                                 "' must be salsanext, salsanext_lean or trajectory_cnn");
  }
  if (waypoints < 2 || waypoints > 200) return rangeError("waypoints", waypoints, "in [2, 200]");
  if (!(waypoint_spacing_m >= 0.1 && waypoint_spacing_m <= 10.0))
    return rangeError("waypoint_spacing_m", waypoint_spacing_m, "in [0.1, 10] m");
  if (base_channels < 4 || base_channels > 256 || base_channels % 4 != 0)
    return rangeError("base_channels", base_channels, "a multiple of 4 in [4, 256]");
  if (downsample < 1 || downsample > 8) return rangeError("downsample", downsample, "in [1, 8]");
  if (depth < 1 || depth > 5) return rangeError("depth", depth, "in [1, 5]");
  if (context_blocks < 1 || context_blocks > 5)
    return rangeError("context_blocks", context_blocks, "in [1, 5]");
  if (!(dropout >= 0.0 && dropout < 1.0)) return rangeError("dropout", dropout, "in [0, 1)");
  if (inputs.empty()) return core::invalidArgument("network.inputs must not be empty");
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    if (std::count(inputs.begin(), inputs.end(), inputs[i]) > 1)
      return core::invalidArgument("network.inputs names '" + inputGroupName(inputs[i]) +
                                   "' twice");
  }
  return core::Status::ok();
}

int NetworkSpec::inputChannels() const {
  int n = 0;
  for (InputGroup g : inputs) n += g == InputGroup::kBev ? 3 : g == InputGroup::kInitial ? 2 : 1;
  return n;
}

bool NetworkSpec::reads(InputGroup group) const {
  return std::find(inputs.begin(), inputs.end(), group) != inputs.end();
}

std::vector<int> NetworkSpec::channelIndices() const {
  std::vector<int> out;
  for (InputGroup g : inputs) {
    if (g == InputGroup::kBev) out.insert(out.end(), {0, 1, 2});
    if (g == InputGroup::kInitial) out.insert(out.end(), {3, 4});
    if (g == InputGroup::kDistance) out.push_back(5);
  }
  return out;
}

std::string NetworkSpec::inputsString() const {
  std::string s;
  for (InputGroup g : inputs) s += (s.empty() ? "" : ", ") + inputGroupName(g);
  return s;
}

core::Expected<NetworkSpec> NetworkSpec::fromYaml(const YAML::Node& node) {
  NetworkSpec s;
  if (!node || node.IsNull()) return s;
  if (!node.IsMap()) return core::invalidArgument("network must be a map");
  if (node["architecture"]) {
    std::string a;
    ORFIELD_RETURN_IF_ERROR(config::readOptional(node, "architecture", "network.architecture", &a));
    if (a == "salsanext")
      s = paper();
    else if (a == "salsanext_lean")
      s = lean();
    else if (a == "trajectory_cnn")
      s = trajectory();
    else
      s.architecture = a;  // validate() names it
  }
  for (const auto& kv : node) {
    const std::string k = kv.first.as<std::string>();
    const YAML::Node v = kv.second;
    if (k == "architecture") continue;
    if (k == "base_channels")
      ORFIELD_RETURN_IF_ERROR(config::readOptional(node, k, "network." + k, &s.base_channels));
    else if (k == "downsample")
      ORFIELD_RETURN_IF_ERROR(config::readOptional(node, k, "network." + k, &s.downsample));
    else if (k == "depth")
      ORFIELD_RETURN_IF_ERROR(config::readOptional(node, k, "network." + k, &s.depth));
    else if (k == "context_blocks")
      ORFIELD_RETURN_IF_ERROR(config::readOptional(node, k, "network." + k, &s.context_blocks));
    else if (k == "dropout")
      ORFIELD_RETURN_IF_ERROR(config::readOptional(node, k, "network." + k, &s.dropout));
    else if (k == "inputs")
      ORFIELD_RETURN_IF_ERROR(readInputs(v, &s.inputs));
    else if (k == "waypoints")
      ORFIELD_RETURN_IF_ERROR(config::readOptional(node, k, "network." + k, &s.waypoints));
    else if (k == "waypoint_spacing_m")
      ORFIELD_RETURN_IF_ERROR(config::readOptional(node, k, "network." + k, &s.waypoint_spacing_m));
    else
      return core::invalidArgument(
          "network." + k +
          " is not a known key (architecture, base_channels, downsample, depth, context_blocks, "
          "dropout, inputs, waypoints, waypoint_spacing_m)");
  }
  ORFIELD_RETURN_IF_ERROR(s.validate());
  return s;
}

YAML::Node NetworkSpec::toYaml() const {
  YAML::Node n;
  n["architecture"] = architecture;
  n["base_channels"] = base_channels;
  n["downsample"] = downsample;
  n["depth"] = depth;
  n["context_blocks"] = context_blocks;
  n["dropout"] = dropout;
  for (InputGroup g : inputs) n["inputs"].push_back(inputGroupName(g));
  if (predictsTrajectory()) {
    n["waypoints"] = waypoints;
    n["waypoint_spacing_m"] = waypoint_spacing_m;
  }
  return n;
}

}  // namespace orfield::learn
