#include "orfield/learn/model_card.hpp"

#include <nlohmann/json.hpp>

#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "orfield/io/atomic_file.hpp"
#include "orfield/observe/curve.hpp"

namespace orfield::learn {

namespace {

// An integer field: a JSON integer that fits T. A float or an out-of-range value (4e30 for a
// depth, found by fuzz_model_card) is an error naming the key, never a float-to-int conversion.
template <class T>
T integerAt(const nlohmann::json& j, const char* key) {
  const nlohmann::json& v = j.at(key);
  constexpr auto kMin = std::numeric_limits<T>::min();
  constexpr auto kMax = std::numeric_limits<T>::max();
  if (v.is_number_unsigned()) {
    const auto x = v.get<std::uint64_t>();
    if (x <= static_cast<std::uint64_t>(kMax)) return static_cast<T>(x);
  } else if (v.is_number_integer()) {
    const auto x = v.get<std::int64_t>();
    if (x >= kMin && x <= kMax) return static_cast<T>(x);
  }
  throw std::out_of_range(std::string("'") + key + "' must be an integer of at most " +
                          std::to_string(kMax) + ", not " + v.dump());
}

template <class T>
T integerOr(const nlohmann::json& j, const char* key, T fallback) {
  return j.contains(key) ? integerAt<T>(j, key) : fallback;
}

nlohmann::json specJson(const NetworkSpec& s) {
  nlohmann::json inputs = nlohmann::json::array();
  for (InputGroup g : s.inputs) inputs.push_back(inputGroupName(g));
  nlohmann::json j = {{"architecture", s.architecture},
                      {"base_channels", s.base_channels},
                      {"downsample", s.downsample},
                      {"depth", s.depth},
                      {"context_blocks", s.context_blocks},
                      {"dropout", s.dropout},
                      {"inputs", inputs}};
  if (s.predictsTrajectory()) {
    j["waypoints"] = s.waypoints;
    j["waypoint_spacing_m"] = s.waypoint_spacing_m;
  }
  return j;
}

core::Expected<NetworkSpec> specFromJson(const nlohmann::json& j) {
  NetworkSpec s;
  s.architecture = j.at("architecture").get<std::string>();
  s.base_channels = integerAt<int>(j, "base_channels");
  s.downsample = integerAt<int>(j, "downsample");
  s.depth = integerAt<int>(j, "depth");
  s.context_blocks = integerAt<int>(j, "context_blocks");
  s.dropout = j.at("dropout").get<double>();
  s.waypoints = integerOr<int>(j, "waypoints", s.waypoints);
  s.waypoint_spacing_m = j.value("waypoint_spacing_m", s.waypoint_spacing_m);
  s.inputs.clear();
  for (const auto& name : j.at("inputs")) {
    auto g = parseInputGroup(name.get<std::string>());
    if (!g) return g.status();
    s.inputs.push_back(*g);
  }
  ORFIELD_RETURN_IF_ERROR(s.validate());
  return s;
}

}  // namespace

std::filesystem::path ModelCard::cardPathFor(const std::filesystem::path& weights) {
  std::filesystem::path p = weights;
  return p.replace_extension(".json");
}

core::Expected<ModelCard> ModelCard::read(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) return core::notFound("model card " + file.string() + " does not exist");
  std::stringstream text;
  text << in.rdbuf();
  ModelCard c;
  try {
    const nlohmann::json j = nlohmann::json::parse(text.str());
    const std::string format = j.at("format").get<std::string>();
    if (format != kFormat) {
      return core::parseError("model card " + file.string() + ": format '" + format + "' is not " +
                              kFormat);
    }
    auto spec = specFromJson(j.at("network"));
    if (!spec) return spec.status().withContext("model card " + file.string());
    c.network = *spec;
    c.rows = integerAt<int>(j.at("grid"), "rows");
    c.cols = integerAt<int>(j.at("grid"), "cols");
    c.resolution_m = j.at("grid").at("resolution_m").get<double>();
    c.normalisation = j.value("normalisation", c.normalisation);
    c.output = j.value("output", c.output);
    c.curve = j.value("curve", "");
    if (!c.curve.empty()) {
      auto kind = observe::parseCurveKind(c.curve);
      if (!kind) return kind.status().withContext("model card " + file.string());
    }
    c.framework_version = j.value("framework_version", "");
    c.parameters = integerOr<std::int64_t>(j, "parameters", 0);
    if (j.contains("training")) {
      const auto& t = j.at("training");
      c.training.towns = t.value("towns", std::vector<std::string>{});
      c.training.validation_town = t.value("validation_town", "");
      c.training.iterations = integerOr<std::int64_t>(t, "iterations", 0);
      c.training.samples = integerOr<std::int64_t>(t, "samples", 0);
      c.training.batch_size = integerOr<int>(t, "batch_size", 0);
      c.training.final_train_loss = t.value("final_train_loss", 0.0);
      c.training.final_val_loss = t.value("final_val_loss", 0.0);
      c.training.identity_val_loss = t.value("identity_val_loss", 0.0);
      c.training.selected_iteration = integerOr<std::int64_t>(t, "selected_iteration", 0);
      c.training.wall_s = t.value("wall_s", 0.0);
      c.training.samples_per_s = t.value("samples_per_s", 0.0);
      c.training.command = t.value("command", "");
    }
  } catch (const nlohmann::json::exception& e) {
    return core::parseError("model card " + file.string() + ": " + e.what());
  } catch (const std::out_of_range& e) {
    return core::parseError("model card " + file.string() + ": " + e.what());
  }
  if (c.rows < 1 || c.cols < 1 || !(c.resolution_m > 0)) {
    return core::parseError("model card " + file.string() + ": grid must be positive");
  }
  if (c.rows % c.network.sideMultiple() != 0 || c.cols % c.network.sideMultiple() != 0) {
    return core::parseError("model card " + file.string() + ": grid " + std::to_string(c.rows) +
                            " x " + std::to_string(c.cols) + " is not a multiple of " +
                            std::to_string(c.network.sideMultiple()) + " (downsample * 2^depth)");
  }
  return c;
}

core::Status ModelCard::write(const std::filesystem::path& file) const {
  const TrainingRecord& t = training;
  nlohmann::json j{{"format", kFormat},
                   {"network", specJson(network)},
                   {"parameters", parameters},
                   {"grid", {{"rows", rows}, {"cols", cols}, {"resolution_m", resolution_m}}},
                   {"normalisation", normalisation},
                   {"output", output},
                   {"framework_version", framework_version},
                   {"training",
                    {{"towns", t.towns},
                     {"validation_town", t.validation_town},
                     {"iterations", t.iterations},
                     {"samples", t.samples},
                     {"batch_size", t.batch_size},
                     {"final_train_loss", t.final_train_loss},
                     {"final_val_loss", t.final_val_loss},
                     {"identity_val_loss", t.identity_val_loss},
                     {"selected_iteration", t.selected_iteration},
                     {"wall_s", t.wall_s},
                     {"samples_per_s", t.samples_per_s},
                     {"command", t.command}}}};
  if (!curve.empty()) j["curve"] = curve;
  return io::writeFileAtomic(file, j.dump(2) + "\n");
}

core::Status ModelCard::checkGrid(const core::GridGeometry& g) const {
  if (g.rows == rows && g.cols == cols && std::abs(g.resolution_m - resolution_m) < 1e-9) {
    return core::Status::ok();
  }
  return core::invalidArgument("the model was trained on a " + std::to_string(rows) + " x " +
                               std::to_string(cols) + " grid at " + std::to_string(resolution_m) +
                               " m, the observation is " + std::to_string(g.rows) + " x " +
                               std::to_string(g.cols) + " at " + std::to_string(g.resolution_m) +
                               " m");
}

}  // namespace orfield::learn
