#include "orfield/sim/sim_config.hpp"

#include "orfield/config/yaml_util.hpp"
#include "orfield/geo/enu.hpp"

namespace orfield::sim {

namespace {

core::Expected<SimConfig> simConfigFrom(const YAML::Node& root, const std::string& origin) {
  SimConfig c;
  if (!root || !root.IsMap()) return core::parseError(origin + ": a sim config must be a YAML map");
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (key == "town" || key == "lidar" || key == "ego" || key == "osm_noise" || key == "anchor" ||
        key == "frames" || key == "seed" || key == "sequence" || key == "vehicle" ||
        key == "interventions") {
      continue;
    }
    return core::invalidArgument(
        origin + ": unknown key '" + key +
        "' (town, lidar, ego, osm_noise, anchor, frames, seed, sequence, vehicle, "
        "interventions)");
  }
  auto town = townParamsFromYaml(root["town"], origin);
  if (!town) return town.status();
  c.town = *town;
  auto lidar = lidarParamsFromYaml(root["lidar"], origin);
  if (!lidar) return lidar.status();
  c.lidar = *lidar;
  auto ego = egoParamsFromYaml(root["ego"], origin);
  if (!ego) return ego.status();
  c.ego = *ego;
  auto vehicle = VehicleParams::fromYaml(root["vehicle"], origin);
  if (!vehicle) return vehicle.status();
  c.vehicle = *vehicle;
  auto interventions = InterventionParams::fromYaml(root["interventions"], origin);
  if (!interventions) return interventions.status();
  c.interventions = *interventions;
  auto noise = osmNoiseParamsFromYaml(root["osm_noise"], origin);
  if (!noise) return noise.status();
  c.osm_noise = *noise;
  try {
    if (root["anchor"]) {
      c.anchor_lat_deg = root["anchor"]["lat_deg"].as<double>(c.anchor_lat_deg);
      c.anchor_lon_deg = root["anchor"]["lon_deg"].as<double>(c.anchor_lon_deg);
    }
    if (root["frames"]) c.frames = root["frames"].as<int>();
    if (root["seed"]) c.seed = root["seed"].as<std::uint64_t>();
    if (root["sequence"]) c.sequence = root["sequence"].as<std::string>();
  } catch (const YAML::Exception& e) {
    return core::invalidArgument(origin +
                                 ": anchor/frames/seed/sequence has the wrong type: " + e.what());
  }
  ORFIELD_RETURN_IF_ERROR(
      geo::checkLatLon(c.anchor_lat_deg, c.anchor_lon_deg, origin + ": anchor"));
  if (c.frames < 1 || c.frames > 100000) {
    return core::invalidArgument(origin + ": frames = " + std::to_string(c.frames) +
                                 " is outside [1, 100000]");
  }
  if (c.sequence.empty() || c.sequence.find('/') != std::string::npos) {
    return core::invalidArgument(origin + ": sequence = '" + c.sequence +
                                 "' must be a folder name like 00");
  }
  return c;
}

}  // namespace

core::Expected<SimConfig> simConfigFromYaml(const YAML::Node& root, const std::string& origin) {
  // yaml-cpp throws on a node of the wrong shape (a key that is not a scalar, a map where a
  // string is read; found by fuzz_sim_config): a parse error naming the file, not an abort.
  try {
    return simConfigFrom(root, origin);
  } catch (const YAML::Exception& e) {
    return core::parseError(origin + ": " + e.what());
  }
}

core::Expected<SimConfig> loadSimConfig(const std::filesystem::path& file) {
  auto root = config::loadYamlFile(file);
  if (!root) return root.status();
  return simConfigFromYaml(*root, file.string());
}

}  // namespace orfield::sim
