#include "conformance_util.hpp"

#include <algorithm>
#include <sstream>

#include "orfield/log/logging.hpp"

namespace orfield::conformance {

std::vector<std::string> builtPluginTypes() {
  std::vector<std::string> types;
  std::stringstream ss(ORFIELD_BUILT_PLUGIN_TYPES);
  std::string t;
  while (std::getline(ss, t, ',')) {
    if (!t.empty()) types.push_back(t);
  }
  std::sort(types.begin(), types.end());
  return types;
}

std::vector<std::string> builtPluginTypes(plugin::PluginKind kind) {
  std::vector<std::string> out;
  for (const std::string& t : builtPluginTypes()) {
    auto found = host().find(t);
    if (found && found.value()->kind == kind) out.push_back(t);
  }
  return out;
}

plugin::PluginHost& host() {
  static plugin::PluginHost* h = [] {
    auto* created =
        new plugin::PluginHost(orfield::log::makeLogger("conformance", spdlog::level::warn));
    created->setSearchPaths({ORFIELD_PLUGIN_BUILD_DIR});
    (void)created->scan();
    return created;
  }();
  return *h;
}

const plugin::PluginInfo& info(const std::string& type) {
  auto found = host().find(type);
  if (!found) {
    ADD_FAILURE() << found.status().message();
    static plugin::PluginInfo empty;
    return empty;
  }
  return *found.value();
}

plugin::PluginContext defaultContext(const std::string& type) {
  plugin::PluginContext ctx;
  ctx.id = type;
  ctx.type = type;
  const plugin::PluginInfo& i = info(type);
  ctx.params = i.schema ? i.schema->defaults() : YAML::Node(YAML::NodeType::Map);
  ctx.config_dir = ORFIELD_SOURCE_DIR;
  return ctx;
}

bool hasRequiredParams(const std::string& type) {
  const plugin::PluginInfo& i = info(type);
  if (!i.schema) return false;
  return std::any_of(i.schema->params.begin(), i.schema->params.end(),
                     [](const config::ParamSpec& p) { return p.required; });
}

// A straight road |y| < 3.5 m as a scan shows it: ground returns on the road and the sidewalks,
// building facades at 6-7 m, nothing behind them; the route along x and its distance map.
core::Observation straightRoadObservation() {
  core::Observation obs;
  obs.geometry = core::GridGeometry::centred(0.16, 400, 400);
  obs.bev = core::Grid<std::array<float, 3>>(obs.geometry, {0.f, 0.f, 0.f});
  obs.distance_map = core::Grid<float>(obs.geometry, 0.f);
  core::Grid<std::uint8_t> free(obs.geometry, 0);
  for (int r = 0; r < obs.geometry.rows; ++r) {
    for (int c = 0; c < obs.geometry.cols; ++c) {
      const double y = std::abs(obs.geometry.centreOf({r, c}).y());
      if (y < 3.5) free.at(r, c) = 1;
      if (y < 6.0)
        obs.bev.at(r, c) = {0.25f, 0.42f, 0.5f};  // ground
      else if (y < 7.0)
        obs.bev.at(r, c) = {0.2f, 1.0f, 0.9f};  // facade
      obs.distance_map->at(r, c) = static_cast<float>(std::max(0.0, 1.0 - y / 32.0));
    }
  }
  obs.free_space = std::move(free);
  for (double x = -20.0; x <= 30.0; x += 0.5) obs.route_window.points.emplace_back(x, 0.0);
  obs.curve = obs.route_window;
  obs.initial_field = core::OrField::uniform(obs.geometry, {1.f, 0.f});
  return obs;
}

std::string testName(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = info.param;
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

}  // namespace orfield::conformance
