#include "orfield/pipeline/stages/plugin_set.hpp"

#include <algorithm>

namespace orfield::pipeline {

plugin::PluginContext PluginSet::contextFor(const std::shared_ptr<State>& state,
                                            const config::PluginSpec& spec) {
  plugin::PluginContext ctx = config::makeContext(*state->experiment, spec, state->logger);
  // Weak references: plugins may keep their context, and the state owns the plugins.
  std::weak_ptr<State> weak = state;
  ctx.field_source =
      [weak](const std::string& id) -> core::Expected<std::shared_ptr<plugin::FieldSource>> {
    auto s = weak.lock();
    if (!s) return core::failedPrecondition("the plugin set of field '" + id + "' is gone");
    return fieldById(s, id);
  };
  ctx.planner = [weak](const std::string& id) -> core::Expected<std::shared_ptr<plugin::Planner>> {
    auto s = weak.lock();
    if (!s) return core::failedPrecondition("the plugin set of planner '" + id + "' is gone");
    return plannerById(s, id);
  };
  return ctx;
}

core::Expected<std::shared_ptr<plugin::FieldSource>> PluginSet::fieldById(
    const std::shared_ptr<State>& state, const std::string& id) {
  if (auto it = state->fields.find(id); it != state->fields.end()) return it->second;
  const config::PluginSpec* spec = state->experiment->findField(id);
  if (!spec) return core::notFound("field id '" + id + "' is not defined under fields:");
  const std::string key = "field:" + id;
  if (!state->in_construction.insert(key).second)
    return core::failedPrecondition("fields." + id + " references itself (a cycle of ids)");
  auto created = state->host->createFieldSource(spec->type, contextFor(state, *spec));
  state->in_construction.erase(key);
  if (!created) return created.status().withContext("fields." + id + " (" + spec->location + ")");
  state->fields[id] = created.value();
  state->field_order.push_back(id);
  return created.value();
}

core::Expected<std::shared_ptr<plugin::Planner>> PluginSet::plannerById(
    const std::shared_ptr<State>& state, const std::string& id) {
  if (auto it = state->planners.find(id); it != state->planners.end()) return it->second;
  const config::PluginSpec* spec = state->experiment->findPlanner(id);
  if (!spec) return core::notFound("planner id '" + id + "' is not defined under planners:");
  const std::string key = "planner:" + id;
  if (!state->in_construction.insert(key).second)
    return core::failedPrecondition("planners." + id + " references itself (a cycle of ids)");
  auto created = state->host->createPlanner(spec->type, contextFor(state, *spec));
  state->in_construction.erase(key);
  if (!created) {
    return created.status().withContext("planners." + id + " (" + spec->location + ")");
  }
  state->planners[id] = created.value();
  state->planner_order.push_back(id);
  return created.value();
}

core::Expected<PluginSet> PluginSet::create(
    const config::Experiment& experiment, plugin::PluginHost& host,
    const std::vector<std::pair<std::string, std::string>>& pairs,
    const std::shared_ptr<spdlog::logger>& logger) {
  PluginSet set;
  set.state_ = std::make_shared<State>();
  set.state_->experiment = &experiment;
  set.state_->host = &host;
  set.state_->logger = logger;
  for (const auto& [field, planner] : pairs) {
    if (field != "none") {
      auto f = fieldById(set.state_, field);
      if (!f) return f.status();
    }
    auto p = plannerById(set.state_, planner);
    if (!p) return p.status();
  }
  return set;
}

core::Expected<std::shared_ptr<plugin::Driver>> PluginSet::createDriver(
    const config::Experiment& experiment, plugin::PluginHost& host,
    const std::shared_ptr<spdlog::logger>& logger) {
  if (!experiment.driver) {
    return core::failedPrecondition(experiment.file.string() +
                                    ": no `driver:` block; the runner needs frames (e.g. "
                                    "driver: {plugin: sim} or {plugin: replay, root: ...})");
  }
  auto driver = host.createDriver(experiment.driver->type,
                                  config::makeContext(experiment, *experiment.driver, logger));
  if (!driver) return driver.status().withContext("driver (" + experiment.driver->location + ")");
  return driver.value();
}

plugin::FieldSource* PluginSet::field(const std::string& id) const {
  auto it = state_->fields.find(id);
  return it == state_->fields.end() ? nullptr : it->second.get();
}

plugin::Planner* PluginSet::planner(const std::string& id) const {
  auto it = state_->planners.find(id);
  return it == state_->planners.end() ? nullptr : it->second.get();
}

std::vector<std::string> usedFieldIds(
    const std::vector<std::pair<std::string, std::string>>& pairs) {
  std::vector<std::string> ids;
  for (const auto& [field, planner] : pairs) {
    if (field != "none" && std::find(ids.begin(), ids.end(), field) == ids.end())
      ids.push_back(field);
  }
  return ids;
}

}  // namespace orfield::pipeline
