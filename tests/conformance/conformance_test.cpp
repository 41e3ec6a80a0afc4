// The generic conformance battery, run against every plugin type the build produces: manifest,
// schema and defaults, unknown-key rejection, create/destroy without leaks, and calls on a
// default-configured instance that return a Status instead of throwing.
#include <gtest/gtest.h>
#include <malloc.h>
#include <unistd.h>

#include <fstream>
#include <regex>

#include "conformance_util.hpp"
#include "orfield/config/experiment.hpp"
#include "orfield/plugin/build_fingerprint.hpp"
#include "orfield/version.hpp"

namespace orfield::conformance {
namespace {

using plugin::PluginKind;

class PluginConformance : public ::testing::TestWithParam<std::string> {};

TEST(ConformanceSetup, EveryBuiltPluginIsFoundByTheHost) {
  ASSERT_FALSE(builtPluginTypes().empty()) << "the build lists no plugin types";
  for (const std::string& type : builtPluginTypes()) {
    EXPECT_TRUE(host().find(type).hasValue()) << host().find(type).status().message();
  }
  EXPECT_TRUE(host().rejected().empty())
      << "a bundled plugin was rejected: " << host().rejected().front().reason.message();
}

TEST_P(PluginConformance, ManifestIsComplete) {
  const plugin::PluginInfo& p = info(GetParam());
  EXPECT_TRUE(std::regex_match(p.type, std::regex("[a-z][a-z0-9_]*"))) << p.type;
  EXPECT_FALSE(p.description.empty());
  EXPECT_EQ(p.description.find('\n'), std::string::npos) << "description must be one line";
  EXPECT_LE(p.description.size(), 120u) << "description must be one short line";
  EXPECT_EQ(p.framework_version, ORFIELD_VERSION_STRING);
  EXPECT_EQ(p.abi_major, static_cast<std::uint32_t>(ORFIELD_ABI_MAJOR));
  EXPECT_EQ(p.abi_minor, static_cast<std::uint32_t>(ORFIELD_ABI_MINOR));
  EXPECT_EQ(p.library.filename().string(), "orfield_plugin_" + p.type + ".so");
  const auto fp = plugin::parseFingerprint(p.fingerprint);
  for (const char* key :
       {"compiler", "cxx11_abi", "eigen", "eigen_max_align_bytes", "boost", "build"}) {
    EXPECT_TRUE(fp.count(key)) << "fingerprint lacks " << key << ": " << p.fingerprint;
  }
  EXPECT_TRUE(
      plugin::compareFingerprints(plugin::hostBuildFingerprint(), p.fingerprint).conflicts.empty());
  ASSERT_TRUE(p.schema);
}

TEST_P(PluginConformance, DefaultsPassTheirOwnSchema) {
  const plugin::PluginInfo& p = info(GetParam());
  ASSERT_TRUE(p.schema);
  const auto issues = p.schema->validate(p.schema->defaults(), p.type + " defaults", p.type, false);
  for (const auto& issue : issues) ADD_FAILURE() << issue.toString();
  for (const config::ParamSpec& spec : p.schema->params) {
    EXPECT_FALSE(spec.description.empty()) << spec.name;
    EXPECT_TRUE(spec.required || !spec.default_value.IsNull() ||
                spec.type == config::ParamType::kMap)
        << spec.name << " has neither a default nor required: true";
  }
}

TEST_P(PluginConformance, UnknownKeyInAnExperimentIsRejectedWithItsPath) {
  const plugin::PluginInfo& p = info(GetParam());
  const std::string section = p.kind == PluginKind::kFieldSource ? "fields"
                              : p.kind == PluginKind::kPlanner   ? "planners"
                                                                 : "driver";
  const std::string path =
      ::testing::TempDir() + "conformance_" + p.type + "_" + std::to_string(::getpid()) + ".yaml";
  {
    std::ofstream out(path);
    if (p.kind == PluginKind::kDriver) {
      out << "driver:\n  plugin: " << p.type << "\n  definitely_not_a_parameter: 1\n";
    } else {
      out << section << ":\n  X:\n    plugin: " << p.type
          << "\n    definitely_not_a_parameter: 1\n";
    }
  }
  plugin::PluginHost h(nullptr);
  h.setSearchPaths({ORFIELD_PLUGIN_BUILD_DIR});
  auto experiment = config::loadExperiment(path, h);
  ASSERT_FALSE(experiment.hasValue());
  const std::string key = p.kind == PluginKind::kDriver ? "driver.definitely_not_a_parameter"
                                                        : section + ".X.definitely_not_a_parameter";
  EXPECT_NE(experiment.status().message().find(key + ": unknown key"), std::string::npos)
      << experiment.status().message();
  const std::string line = p.kind == PluginKind::kDriver ? ":3:" : ":4:";
  EXPECT_NE(experiment.status().message().find(path + line), std::string::npos)
      << "the message must give file:line: " << experiment.status().message();
}

std::size_t heapInUse() { return mallinfo2().uordblks; }

TEST_P(PluginConformance, HundredCreateDestroyCyclesLeakNothing) {
  const std::string type = GetParam();
  const plugin::PluginInfo& p = info(type);
  auto cycle = [&] {
    const plugin::PluginContext ctx = defaultContext(type);
    core::Status status;
    switch (p.kind) {
      case PluginKind::kFieldSource:
        status = host().createFieldSource(type, ctx).status();
        break;
      case PluginKind::kPlanner:
        status = host().createPlanner(type, ctx).status();
        break;
      case PluginKind::kDriver:
        status = host().createDriver(type, ctx).status();
        break;
    }
    return status;
  };
  const core::Status first = cycle();
  if (hasRequiredParams(type)) {
    // Defaults alone cannot configure it: creation must fail cleanly, naming the problem.
    EXPECT_FALSE(first.isOk()) << type << " has required parameters but configured without them";
  } else {
    ASSERT_TRUE(first.isOk()) << first.toString();
  }
  for (int i = 0; i < 4; ++i) (void)cycle();  // warm-up: lazy statics, logger sinks
  const std::size_t before = heapInUse();
  for (int i = 0; i < 100; ++i) (void)cycle();
  const std::size_t after = heapInUse();
  EXPECT_EQ(host().liveInstances(), 0);
  EXPECT_LT(static_cast<long>(after) - static_cast<long>(before), 256 * 1024)
      << "heap grew by " << (after - before) << " bytes over 100 create/destroy cycles";
}

TEST_P(PluginConformance, CallsOnADefaultInstanceReturnAStatus) {
  const std::string type = GetParam();
  if (hasRequiredParams(type))
    GTEST_SKIP() << type << " needs required parameters to be configured";
  const plugin::PluginInfo& p = info(type);
  const core::Observation obs = straightRoadObservation();
  switch (p.kind) {
    case PluginKind::kFieldSource: {
      auto source = host().createFieldSource(type, defaultContext(type));
      ASSERT_TRUE(source.hasValue()) << source.status().toString();
      core::OrField field;
      EXPECT_NO_THROW((void)source.value()->compute(core::Observation{}, &field));
      core::Status status;
      EXPECT_NO_THROW(status = source.value()->compute(obs, &field));
      if (status.isOk()) {
        EXPECT_EQ(field.geometry(), obs.geometry);
        EXPECT_TRUE(field.validate().isOk()) << field.validate().toString();
      }
      break;
    }
    case PluginKind::kPlanner: {
      auto planner = host().createPlanner(type, defaultContext(type));
      ASSERT_TRUE(planner.hasValue()) << planner.status().toString();
      plugin::PlanResult result;
      EXPECT_NO_THROW((void)planner.value()->plan(plugin::PlanRequest{}, &result));
      const core::OrField field = core::OrField::uniform(obs.geometry, {1.f, 0.f});
      plugin::PlanRequest request;
      request.observation = &obs;
      request.field = &field;
      core::Status status;
      EXPECT_NO_THROW(status = planner.value()->plan(request, &result));
      if (status.isOk()) {
        ASSERT_FALSE(result.path.empty());
        for (const auto& pt : result.path.points) EXPECT_TRUE(pt.allFinite());
      }
      break;
    }
    case PluginKind::kDriver: {
      auto driver = host().createDriver(type, defaultContext(type));
      if (!driver) {
        // A driver may need data that defaults cannot point at; it must say so, not crash.
        EXPECT_FALSE(driver.status().message().empty());
        break;
      }
      core::Frame frame;
      for (int i = 0; i < 3; ++i) EXPECT_NO_THROW((void)driver.value()->next(&frame));
      break;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllPlugins, PluginConformance, ::testing::ValuesIn(builtPluginTypes()),
                         testName);

}  // namespace
}  // namespace orfield::conformance
