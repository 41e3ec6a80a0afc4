// Test helper shared by the planner plugins' tests: loads a planner type through the plugin host
// with its schema defaults merged under the given parameters (as an experiment would).
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "orfield/log/logging.hpp"
#include "orfield/plugin/plugin_host.hpp"

namespace orfield_planner_test {

inline std::shared_ptr<orfield::plugin::Planner> loadPlanner(
    orfield::plugin::PluginHost& host, const std::string& dir, const std::string& type,
    const YAML::Node& params = {}, orfield::plugin::PluginContext ctx = {}) {
  host.setSearchPaths({dir});
  EXPECT_TRUE(host.scan().isOk());
  auto info = host.find(type);
  EXPECT_TRUE(info.hasValue()) << info.status().message();
  if (!info) return nullptr;
  YAML::Node merged = info.value()->schema->defaults();
  for (const auto& kv : params) merged[kv.first.as<std::string>()] = kv.second;
  const auto issues = info.value()->schema->validate(merged, "test", "planners." + type);
  EXPECT_TRUE(issues.empty()) << orfield::config::issuesToStatus(issues).message();
  ctx.id = type;
  ctx.type = type;
  ctx.params = merged;
  ctx.logger = host.logger();
  auto planner = host.createPlanner(type, ctx);
  EXPECT_TRUE(planner.hasValue()) << planner.status().message();
  return planner ? planner.value() : nullptr;
}

}  // namespace orfield_planner_test
