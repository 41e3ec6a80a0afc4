// PluginSet: the configured instances of one experiment, created once by id and shared. Field
// sources and planners may reach each other by id through their context (`masked` wraps a field
// source, `ceres_smoothed` a planner); those references resolve to the same instances, and a
// cycle is an error that names the ids.
#pragma once

#include <spdlog/logger.h>

#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "orfield/config/experiment.hpp"
#include "orfield/core/expected.hpp"
#include "orfield/export.hpp"
#include "orfield/plugin/driver.hpp"
#include "orfield/plugin/field_source.hpp"
#include "orfield/plugin/planner.hpp"
#include "orfield/plugin/plugin_host.hpp"

namespace orfield::pipeline {

class ORFIELD_API PluginSet {
 public:
  // Creates every field source and planner named by `pairs` (and what they reference).
  static core::Expected<PluginSet> create(
      const config::Experiment& experiment, plugin::PluginHost& host,
      const std::vector<std::pair<std::string, std::string>>& pairs,
      const std::shared_ptr<spdlog::logger>& logger);

  // A fresh driver of the experiment (each call creates a new instance: runners that align the
  // route on the whole sequence stream it twice). Fails when the experiment has no driver.
  static core::Expected<std::shared_ptr<plugin::Driver>> createDriver(
      const config::Experiment& experiment, plugin::PluginHost& host,
      const std::shared_ptr<spdlog::logger>& logger);

  // Null when the id was not created.
  plugin::FieldSource* field(const std::string& id) const;
  plugin::Planner* planner(const std::string& id) const;
  // Ids in creation order (dependencies first).
  const std::vector<std::string>& fieldIds() const { return state_->field_order; }
  const std::vector<std::string>& plannerIds() const { return state_->planner_order; }

 private:
  struct State {
    const config::Experiment* experiment = nullptr;
    plugin::PluginHost* host = nullptr;
    std::shared_ptr<spdlog::logger> logger;
    std::map<std::string, std::shared_ptr<plugin::FieldSource>> fields;
    std::map<std::string, std::shared_ptr<plugin::Planner>> planners;
    std::vector<std::string> field_order, planner_order;
    std::set<std::string> in_construction;  // "field:Id" / "planner:Id"
  };
  static core::Expected<std::shared_ptr<plugin::FieldSource>> fieldById(
      const std::shared_ptr<State>& state, const std::string& id);
  static core::Expected<std::shared_ptr<plugin::Planner>> plannerById(
      const std::shared_ptr<State>& state, const std::string& id);
  static plugin::PluginContext contextFor(const std::shared_ptr<State>& state,
                                          const config::PluginSpec& spec);

  std::shared_ptr<State> state_;
};

// The distinct field ids of (field, planner) pairs, in pair order, without `none`.
ORFIELD_API std::vector<std::string> usedFieldIds(
    const std::vector<std::pair<std::string, std::string>>& pairs);

}  // namespace orfield::pipeline
