// The plugin host: search path order, discovery by manifest, creation with defaults, and library
// lifetime (objects outlive the host that made them).
#include "orfield/plugin/plugin_host.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

#include "orfield/log/logging.hpp"
#include "orfield/version.hpp"

namespace orfield::plugin {
namespace {

std::shared_ptr<spdlog::logger> quiet() { return log::makeLogger("test", spdlog::level::off); }

TEST(PluginHost, DefaultSearchPathStartsNextToTheBinaryThenPrefixThenEnvironment) {
  ::setenv("ORFIELD_PLUGIN_PATH", "/opt/a:/opt/b", 1);
  const auto paths = PluginHost::defaultSearchPaths();
  ::unsetenv("ORFIELD_PLUGIN_PATH");
  ASSERT_GE(paths.size(), 3u);
  EXPECT_EQ(paths[0].filename(), "plugins");
  EXPECT_EQ(paths[0].parent_path().parent_path().filename(), "lib");
  EXPECT_EQ(paths[1], std::filesystem::path(ORFIELD_INSTALL_PLUGIN_DIR).lexically_normal());
  EXPECT_EQ(paths[paths.size() - 2], "/opt/a");
  EXPECT_EQ(paths.back(), "/opt/b");
}

TEST(PluginHost, ScanFindsTheTemplateWithItsLibraryPathAndSchema) {
  PluginHost host(quiet());
  host.setSearchPaths({"/nonexistent/dir", ORFIELD_PLUGIN_BUILD_DIR});
  ASSERT_TRUE(host.scan().isOk());
  auto info = host.find("template");
  ASSERT_TRUE(info.hasValue()) << info.status().message();
  EXPECT_EQ(info.value()->kind, PluginKind::kPlanner);
  EXPECT_EQ(info.value()->library,
            std::filesystem::path(ORFIELD_PLUGIN_BUILD_DIR) / "orfield_plugin_template.so");
  ASSERT_TRUE(info.value()->schema);
  EXPECT_NE(info.value()->schema->find("length_m"), nullptr);
}

TEST(PluginHost, AWrongKindIsAnErrorNotACast) {
  PluginHost host(quiet());
  host.setSearchPaths({ORFIELD_PLUGIN_BUILD_DIR});
  ASSERT_TRUE(host.scan().isOk());
  auto source = host.createFieldSource("template", {});
  ASSERT_FALSE(source.hasValue());
  EXPECT_NE(source.status().message().find("is a planner, not a field_source"), std::string::npos);
}

TEST(PluginHost, EmptyParamsMeanTheSchemaDefaults) {
  PluginHost host(quiet());
  host.setSearchPaths({ORFIELD_PLUGIN_BUILD_DIR});
  ASSERT_TRUE(host.scan().isOk());
  auto planner = host.createPlanner("template", {});
  ASSERT_TRUE(planner.hasValue()) << planner.status().message();
  PlanResult result;
  ASSERT_TRUE(planner.value()->plan({}, &result).isOk());
  EXPECT_NEAR(result.path.lengthM(), 20.0, 1e-9);  // length_m default
}

TEST(PluginHost, ObjectsKeepTheirLibraryLoadedAfterTheHostIsGone) {
  std::shared_ptr<Planner> planner;
  {
    PluginHost host(quiet());
    host.setSearchPaths({ORFIELD_PLUGIN_BUILD_DIR});
    ASSERT_TRUE(host.scan().isOk());
    auto created = host.createPlanner("template", {});
    ASSERT_TRUE(created.hasValue());
    planner = created.value();
    EXPECT_EQ(host.liveInstances(), 1);
  }
  PlanResult result;
  EXPECT_TRUE(planner->plan({}, &result).isOk());  // would crash if the library were unloaded
  EXPECT_FALSE(result.path.empty());
}

TEST(PluginHost, OneDirectorySpelledTwiceIsSearchedOnce) {
  PluginHost host(quiet());
  host.setSearchPaths(
      {ORFIELD_PLUGIN_BUILD_DIR, ORFIELD_PLUGIN_BUILD_DIR "/.", ORFIELD_PLUGIN_BUILD_DIR "/"});
  EXPECT_EQ(host.searchPaths().size(), 1u);
  ASSERT_TRUE(host.scan().isOk());
  EXPECT_TRUE(host.rejected().empty());
}

TEST(PluginHost, TheFirstLibraryOfATypeWinsAndLaterOnesAreReportedShadowed) {
  namespace fs = std::filesystem;
  const fs::path copy_dir = fs::path(::testing::TempDir()) / "orfield_shadow_copy";
  fs::create_directories(copy_dir);
  fs::copy_file(fs::path(ORFIELD_PLUGIN_BUILD_DIR) / "orfield_plugin_template.so",
                copy_dir / "orfield_plugin_template.so", fs::copy_options::overwrite_existing);
  PluginHost host(quiet());
  host.setSearchPaths({ORFIELD_PLUGIN_BUILD_DIR, copy_dir});
  ASSERT_TRUE(host.scan().isOk());
  auto info = host.find("template");
  ASSERT_TRUE(info.hasValue());
  EXPECT_EQ(info.value()->library.parent_path(), fs::path(ORFIELD_PLUGIN_BUILD_DIR));
  bool shadowed = false;
  for (const auto& r : host.rejected()) {
    shadowed = shadowed || (r.library.parent_path() == copy_dir &&
                            r.reason.message().find("shadowed by") != std::string::npos);
  }
  EXPECT_TRUE(shadowed);
}

}  // namespace
}  // namespace orfield::plugin
