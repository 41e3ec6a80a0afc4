#include "orfield/pipeline/settings/drive_settings.hpp"

#include <cmath>
#include <set>

namespace fs = std::filesystem;

namespace orfield::pipeline {
namespace {

core::Status readScenes(const YAML::Node& node, const fs::path& base_dir,
                        std::vector<DriveScene>* scenes) {
  if (!node.IsSequence()) return core::invalidArgument("drive.scenes must be a list");
  std::set<std::string> ids;
  for (const YAML::Node& s : node) {
    if (!s.IsMap() || !s["id"] || !s["sim"])
      return core::invalidArgument("drive.scenes: each scene needs id: and sim:");
    for (const auto& kv : s) {
      const std::string key = kv.first.as<std::string>();
      if (key != "id" && key != "sim")
        return core::invalidArgument("drive.scenes: unknown key '" + key + "' (id, sim)");
    }
    DriveScene scene{s["id"].as<std::string>(), s["sim"].as<std::string>()};
    if (!ids.insert(scene.id).second)
      return core::invalidArgument("drive.scenes: scene id '" + scene.id + "' appears twice");
    if (scene.sim_config.is_relative()) scene.sim_config = base_dir / scene.sim_config;
    scene.sim_config = fs::absolute(scene.sim_config).lexically_normal();
    if (!fs::exists(scene.sim_config))
      return core::notFound("drive.scenes." + scene.id + ".sim: " + scene.sim_config.string() +
                            " does not exist");
    scenes->push_back(std::move(scene));
  }
  return core::Status::ok();
}

}  // namespace

core::Status DriveSettings::validate() const {
  if (scenes.empty()) return core::invalidArgument("drive.scenes: no scene");
  if (starts < 1 || starts > 100) return core::invalidArgument("drive.starts must be in [1, 100]");
  if (!(time_limit_s > 0.0 && time_limit_s <= 86400.0))
    return core::invalidArgument("drive.time_limit_s must be in (0, 86400]");
  if (!(cycle_budget_ms > 0.0 && cycle_budget_ms <= 10000.0))
    return core::invalidArgument("drive.cycle_budget_ms must be in (0, 10000]");
  if (!(realtime_factor >= 0.0 && realtime_factor <= 1000.0))
    return core::invalidArgument("drive.realtime_factor must be in [0, 1000]");
  if (!(tour_coverage > 0.0 && tour_coverage <= 1.0))
    return core::invalidArgument("drive.tour_coverage must be in (0, 1]");
  return core::Status::ok();
}

core::Expected<DriveSettings> DriveSettings::fromYaml(const YAML::Node& node,
                                                      const fs::path& base_dir) {
  DriveSettings d;
  if (!node || node.IsNull()) return d;
  if (!node.IsMap()) return core::invalidArgument("drive: must be a map");
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    try {
      if (key == "scenes") {
        ORFIELD_RETURN_IF_ERROR(readScenes(kv.second, base_dir, &d.scenes));
      } else if (key == "starts") {
        d.starts = kv.second.as<int>();
      } else if (key == "time_limit_s") {
        d.time_limit_s = kv.second.as<double>();
      } else if (key == "cycle_budget_ms") {
        d.cycle_budget_ms = kv.second.as<double>();
      } else if (key == "realtime_factor") {
        d.realtime_factor = kv.second.as<double>();
      } else if (key == "tour_coverage") {
        d.tour_coverage = kv.second.as<double>();
      } else {
        return core::invalidArgument("unknown key drive." + key +
                                     " (scenes, starts, time_limit_s, cycle_budget_ms, "
                                     "realtime_factor, tour_coverage)");
      }
    } catch (const YAML::Exception&) {
      return core::invalidArgument("drive." + key + " has the wrong type");
    }
  }
  ORFIELD_RETURN_IF_ERROR(d.validate());
  return d;
}

}  // namespace orfield::pipeline
