// Test support for the field-source plugins: hand-made observations (corridors, junctions) built
// in memory, loading a field plugin through the plugin host, and the plugin tests' fixture.
// Header-only, tests only.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <utility>

#include "orfield/core/observation.hpp"
#include "orfield/log/logging.hpp"
#include "orfield/observe/curve.hpp"
#include "orfield/observe/initial_field.hpp"
#include "orfield/plugin/plugin_host.hpp"

namespace orfield_test {

namespace core = orfield::core;

// A 100 x 100 grid at 0.32 m (ego at the centre).
inline core::GridGeometry smallGrid() { return core::GridGeometry::centred(0.32, 100, 100); }

// Free space = cells whose centre satisfies `inside(x, y)`; the route goes through `route`.
template <class Inside>
core::Observation makeScene(Inside inside, std::vector<Eigen::Vector2d> route,
                            core::GridGeometry g = smallGrid()) {
  core::Observation obs;
  obs.geometry = g;
  obs.bev = core::Grid<std::array<float, 3>>(g, {0.f, 0.f, 0.f});
  core::Grid<std::uint8_t> free(g, 0);
  for (int r = 0; r < g.rows; ++r) {
    for (int c = 0; c < g.cols; ++c) {
      const Eigen::Vector2d p = g.centreOf({r, c});
      free.at(r, c) = inside(p.x(), p.y()) ? 1 : 0;
    }
  }
  obs.free_space = free;
  obs.full_free_space = free;
  obs.route_window.points = std::move(route);
  auto curve = orfield::observe::fitCurve(obs.route_window, {});
  if (curve) {
    obs.curve = curve->path();
    core::OrField f;
    core::Grid<float> d;
    orfield::observe::initialFieldFromCurve(*curve, g, {}, &f, &d);
    obs.initial_field = f;
    obs.distance_map = d;
  }
  return obs;
}

// A straight corridor along x, |y| <= 3 m, the route straight ahead.
inline core::Observation corridorScene() {
  return makeScene([](double, double y) { return std::abs(y) <= 3.0; },
                   {{-15.0, 0.0}, {0.0, 0.0}, {15.0, 0.0}});
}

// A T-junction: the road comes from behind (|y| <= 3, x <= 8) and meets a cross road
// (|x - 11| <= 3); the route turns left (+y).
inline core::Observation tJunctionScene() {
  return makeScene(
      [](double x, double y) {
        return (std::abs(y) <= 3.0 && x <= 14.0) || (std::abs(x - 11.0) <= 3.0);
      },
      {{-10.0, 0.0}, {0.0, 0.0}, {11.0, 0.0}, {11.0, 5.0}, {11.0, 15.0}});
}

struct LoadedSources {
  std::unique_ptr<orfield::plugin::PluginHost> host;
  std::map<std::string, std::shared_ptr<orfield::plugin::FieldSource>> by_id;
};

// Creates `type` with `params` over its schema defaults; other ids (for wrappers) resolve in
// `loaded`. Returns null (and records a test failure) on error.
inline std::shared_ptr<orfield::plugin::FieldSource> loadField(LoadedSources* loaded,
                                                               const std::string& dir,
                                                               const std::string& id,
                                                               const std::string& type,
                                                               YAML::Node params = {}) {
  if (!loaded->host) {
    loaded->host = std::make_unique<orfield::plugin::PluginHost>(
        orfield::log::makeLogger("test", spdlog::level::warn));
    loaded->host->setSearchPaths({dir});
    EXPECT_TRUE(loaded->host->scan().isOk());
  }
  auto info = loaded->host->find(type);
  EXPECT_TRUE(info.hasValue()) << info.status().message();
  if (!info) return nullptr;
  YAML::Node merged = info.value()->schema->defaults();
  for (const auto& kv : params) merged[kv.first.as<std::string>()] = kv.second;
  const auto issues = info.value()->schema->validate(merged, "test", "fields." + id);
  EXPECT_TRUE(issues.empty()) << orfield::config::issuesToStatus(issues).message();
  orfield::plugin::PluginContext ctx;
  ctx.id = id;
  ctx.type = type;
  ctx.params = merged;
  ctx.logger = orfield::log::makeLogger(id, spdlog::level::warn);
  ctx.field_source = [loaded](const std::string& other)
      -> core::Expected<std::shared_ptr<orfield::plugin::FieldSource>> {
    auto it = loaded->by_id.find(other);
    if (it == loaded->by_id.end()) return core::notFound("no field source with id '" + other + "'");
    return it->second;
  };
  auto source = loaded->host->createFieldSource(type, ctx);
  EXPECT_TRUE(source.hasValue()) << source.status().message();
  if (!source) return nullptr;
  loaded->by_id[id] = source.value();
  return source.value();
}

// Fixture of the field-plugin tests: sources loaded from the test's FIELD_PLUGIN_DIR (override
// pluginDir() otherwise) and computed on a scene. Failures name the source and the status.
class FieldSourceTest : public ::testing::Test {
 protected:
  virtual std::string pluginDir() const {
#ifdef FIELD_PLUGIN_DIR
    return FIELD_PLUGIN_DIR;
#else
    return {};
#endif
  }

  // loadField() over this fixture's host: `type` as field `id`, params over the schema defaults.
  std::shared_ptr<orfield::plugin::FieldSource> load(const std::string& id, const std::string& type,
                                                     YAML::Node params = {}) {
    return loadField(&loaded_, pluginDir(), id, type, std::move(params));
  }

  // Computes `source` on `obs` into *field; success only when it succeeds and the field is valid.
  static ::testing::AssertionResult compute(orfield::plugin::FieldSource* source,
                                            const core::Observation& obs, core::OrField* field) {
    if (source == nullptr) return ::testing::AssertionFailure() << "no field source";
    const core::Status st = source->compute(obs, field);
    if (!st.isOk()) return ::testing::AssertionFailure() << "compute: " << st.message();
    const core::Status valid = field->validate();
    if (!valid.isOk()) return ::testing::AssertionFailure() << "field: " << valid.message();
    return ::testing::AssertionSuccess();
  }

  LoadedSources loaded_;
};

// Angle [deg] between a field vector and a body-frame direction.
inline double angleDeg(const Eigen::Vector2f& v, const Eigen::Vector2d& d) {
  const double a = std::atan2(v.y(), v.x()) - std::atan2(d.y(), d.x());
  return std::abs(std::remainder(a, 2 * M_PI)) * 180.0 / M_PI;
}

}  // namespace orfield_test
