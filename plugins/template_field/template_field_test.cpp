// Behaviour of the template field source, loaded through the plugin host like any other plugin.
#include <gtest/gtest.h>

#include "orfield/log/logging.hpp"
#include "orfield/plugin/plugin_host.hpp"

namespace {

std::shared_ptr<orfield::plugin::FieldSource> loadField(orfield::plugin::PluginHost& host,
                                                        YAML::Node params = {}) {
  host.setSearchPaths({TEMPLATE_FIELD_PLUGIN_DIR});
  EXPECT_TRUE(host.scan().isOk());
  auto info = host.find("template_field");
  EXPECT_TRUE(info.hasValue()) << info.status().message();
  if (!info) return nullptr;
  orfield::plugin::PluginContext ctx;
  ctx.params = info.value()->schema->defaults();
  for (const auto& kv : params) ctx.params[kv.first.as<std::string>()] = kv.second;
  auto source = host.createFieldSource("template_field", ctx);
  EXPECT_TRUE(source.hasValue()) << source.status().message();
  return source ? source.value() : nullptr;
}

orfield::core::Observation observationWithRoute(std::vector<Eigen::Vector2d> route) {
  orfield::core::Observation obs;
  obs.geometry = orfield::core::GridGeometry::centred(0.5, 40, 30);
  obs.route_window.points = std::move(route);
  return obs;
}

TEST(TemplateField, PointsAtTheRoutePointAheadWithTheGivenStrength) {
  orfield::plugin::PluginHost host(orfield::log::makeLogger("test", spdlog::level::warn));
  YAML::Node params;
  params["lookahead_m"] = 4.0;
  params["strength"] = 0.5;
  auto source = loadField(host, params);
  ASSERT_TRUE(source);
  // The route runs 2 m ahead, then turns left: 4 m along it from the ego lies (2, 2).
  const auto obs =
      observationWithRoute({{-2.0, 0.0}, {0.0, 0.0}, {2.0, 0.0}, {2.0, 2.0}, {2.0, 6.0}});
  orfield::core::OrField field;
  ASSERT_TRUE(source->compute(obs, &field).isOk());
  EXPECT_EQ(field.geometry(), obs.geometry);
  const Eigen::Vector2f v = field.at({3, 7});
  EXPECT_NEAR(v.x(), 0.5f * std::sqrt(0.5f), 1e-6);
  EXPECT_NEAR(v.y(), 0.5f * std::sqrt(0.5f), 1e-6);
  EXPECT_NEAR(field.strength({39, 29}), 0.5f, 1e-6);
}

TEST(TemplateField, WithoutARouteSaysSo) {
  orfield::plugin::PluginHost host(orfield::log::makeLogger("test", spdlog::level::warn));
  auto source = loadField(host);
  ASSERT_TRUE(source);
  orfield::core::OrField field;
  const auto status = source->compute(observationWithRoute({}), &field);
  EXPECT_EQ(status.code(), orfield::core::StatusCode::kFailedPrecondition);
  EXPECT_NE(status.message().find("no route window"), std::string::npos) << status.message();
}

}  // namespace
