#include "orfield/observe/field_set.hpp"

#include <map>
#include <set>

#include "orfield/log/logging.hpp"

namespace orfield::observe {

YAML::Node defaultFieldsYaml() {
  return YAML::Load(
      "Ne: {plugin: nearest}\n"
      "IOr: {plugin: initial}\n"
      "Di: {plugin: dijkstra}\n"
      "Di_full: {plugin: dijkstra, observation: full}\n"
      "Gr: {plugin: gradient}\n"
      "Gr_full: {plugin: gradient, observation: full}\n"
      "FS_IOr: {plugin: masked, source: IOr}\n"
      "DOr: {plugin: deep}\n"
      "FS_DOr: {plugin: masked, source: DOr}\n");
}

core::Expected<FieldSet> createFieldSet(const YAML::Node& fields, plugin::PluginHost& host,
                                        const std::string& file) {
  if (!fields || !fields.IsMap())
    return core::invalidArgument(file + ": fields must be a map of id -> {plugin: type, ...}");
  std::map<std::string, std::shared_ptr<plugin::FieldSource>> made;
  std::set<std::string> in_progress;
  std::function<core::Expected<std::shared_ptr<plugin::FieldSource>>(const std::string&)> make;
  make = [&](const std::string& id) -> core::Expected<std::shared_ptr<plugin::FieldSource>> {
    if (auto it = made.find(id); it != made.end()) return it->second;
    const YAML::Node spec = fields[id];
    if (!spec) return core::notFound(file + ": fields." + id + " does not exist");
    if (!spec.IsMap() || !spec["plugin"])
      return core::invalidArgument(file + ": fields." + id + ": needs plugin: <type>");
    if (!in_progress.insert(id).second)
      return core::invalidArgument(file + ": fields." + id + " wraps itself (cycle)");
    const std::string type = spec["plugin"].as<std::string>();
    auto info = host.find(type);
    if (!info) return info.status().withContext(file + ": fields." + id);
    YAML::Node params =
        info.value()->schema ? info.value()->schema->defaults() : YAML::Node(YAML::NodeType::Map);
    YAML::Node given(YAML::NodeType::Map);
    for (const auto& kv : spec) {
      const std::string key = kv.first.as<std::string>();
      if (key == "plugin") continue;
      params[key] = kv.second;
      given[key] = kv.second;
    }
    if (info.value()->schema) {
      auto issues = info.value()->schema->validate(params, file, "fields." + id);
      ORFIELD_RETURN_IF_ERROR(config::issuesToStatus(issues));
    }
    plugin::PluginContext ctx;
    ctx.id = id;
    ctx.type = type;
    ctx.params = params;
    ctx.logger = log::makeLogger(id, spdlog::level::warn);
    ctx.field_source = make;
    auto source = host.createFieldSource(type, ctx);
    in_progress.erase(id);
    if (!source) return source.status().withContext(file + ": fields." + id);
    made[id] = source.value();
    return source.value();
  };
  FieldSet set;
  for (const auto& kv : fields) {
    const std::string id = kv.first.as<std::string>();
    auto s = make(id);
    if (!s) return s.status();
    set.sources.push_back({id, s.value()});
  }
  return set;
}

}  // namespace orfield::observe
