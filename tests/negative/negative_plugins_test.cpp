// The host refuses broken plugin libraries with a message that names the file, what is wrong and
// the fix; exceptions thrown by a plugin come back as a Status.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "orfield/log/logging.hpp"
#include "orfield/plugin/build_fingerprint.hpp"
#include "orfield/plugin/plugin_host.hpp"
#include "orfield/version.hpp"

namespace fs = std::filesystem;
using orfield::core::StatusCode;
using orfield::plugin::PluginHost;

namespace {

fs::path negativeLib(const std::string& name) {
  return fs::path(ORFIELD_NEGATIVE_PLUGIN_DIR) / name / ("orfield_plugin_" + name + ".so");
}

PluginHost quietHost() {
  return PluginHost(orfield::log::makeLogger("negative", spdlog::level::off));
}

TEST(NegativePlugins, MissingLibraryIsNotFoundAndNamesTheFile) {
  PluginHost host = quietHost();
  auto loaded = host.loadLibrary("/nonexistent/orfield_plugin_ghost.so");
  ASSERT_FALSE(loaded.hasValue());
  EXPECT_EQ(loaded.status().code(), StatusCode::kNotFound);
  EXPECT_NE(loaded.status().message().find("/nonexistent/orfield_plugin_ghost.so"),
            std::string::npos);
}

TEST(NegativePlugins, LibraryWithoutManifestIsRejectedWithTheFix) {
  PluginHost host = quietHost();
  const fs::path lib = negativeLib("no_manifest");
  auto loaded = host.loadLibrary(lib);
  ASSERT_FALSE(loaded.hasValue());
  const std::string& m = loaded.status().message();
  EXPECT_NE(m.find(lib.string()), std::string::npos) << m;
  EXPECT_NE(m.find("orfield_plugin_manifest"), std::string::npos) << m;
  EXPECT_NE(m.find("Fix:"), std::string::npos) << m;
  ASSERT_EQ(host.rejected().size(), 1u);
}

TEST(NegativePlugins, FileThatIsNotASharedLibraryIsRejected) {
  const fs::path dir = fs::path(::testing::TempDir()) / "orfield_garbage_plugin";
  fs::create_directories(dir);
  const fs::path lib = dir / "orfield_plugin_garbage.so";
  std::ofstream(lib) << "this is not an ELF file";
  PluginHost host = quietHost();
  auto loaded = host.loadLibrary(lib);
  ASSERT_FALSE(loaded.hasValue());
  EXPECT_NE(loaded.status().message().find(lib.string()), std::string::npos);
}

TEST(NegativePlugins, AbiMajorMismatchIsRefusedNamingBothAbis) {
  PluginHost host = quietHost();
  auto loaded = host.loadLibrary(negativeLib("abi_major"));
  ASSERT_FALSE(loaded.hasValue());
  EXPECT_EQ(loaded.status().code(), StatusCode::kAbiMismatch);
  const std::string& m = loaded.status().message();
  EXPECT_NE(m.find("plugin ABI 999.0"), std::string::npos) << m;
  EXPECT_NE(m.find("host ABI " + std::to_string(ORFIELD_ABI_MAJOR)), std::string::npos) << m;
  EXPECT_NE(m.find("Fix: rebuild"), std::string::npos) << m;
}

TEST(NegativePlugins, FingerprintMismatchIsRefusedNamingBothFingerprints) {
  PluginHost host = quietHost();
  auto loaded = host.loadLibrary(negativeLib("fingerprint_mismatch"));
  ASSERT_FALSE(loaded.hasValue());
  EXPECT_EQ(loaded.status().code(), StatusCode::kAbiMismatch);
  const std::string& m = loaded.status().message();
  EXPECT_NE(m.find("eigen_max_align_bytes: host 16, plugin 32"), std::string::npos) << m;
  EXPECT_NE(m.find(orfield::plugin::hostBuildFingerprint()), std::string::npos) << m;
  EXPECT_NE(m.find("eigen_max_align_bytes=32"), std::string::npos) << m;
  EXPECT_NE(m.find("Fix:"), std::string::npos) << m;
}

TEST(NegativePlugins, ThrowingConstructorBecomesAStatus) {
  PluginHost host = quietHost();
  ASSERT_TRUE(host.loadLibrary(negativeLib("throwing_factory")).hasValue());
  auto planner = host.createPlanner("throwing_factory", {});
  ASSERT_FALSE(planner.hasValue());
  EXPECT_EQ(planner.status().code(), StatusCode::kInternal);
  EXPECT_NE(planner.status().message().find("constructor failure on purpose"), std::string::npos)
      << planner.status().message();
  EXPECT_EQ(host.liveInstances(), 0);
}

TEST(NegativePlugins, ThrowingCallBecomesAStatusNamingPluginAndCall) {
  PluginHost host = quietHost();
  ASSERT_TRUE(host.loadLibrary(negativeLib("throwing_call")).hasValue());
  auto planner = host.createPlanner("throwing_call", {});
  ASSERT_TRUE(planner.hasValue()) << planner.status().message();
  orfield::plugin::PlanResult result;
  orfield::core::Status status;
  EXPECT_NO_THROW(status = planner.value()->plan({}, &result));
  EXPECT_EQ(status.code(), StatusCode::kInternal);
  EXPECT_NE(status.message().find("'throwing_call' threw in plan(): plan failure on purpose"),
            std::string::npos)
      << status.message();
}

TEST(NegativePlugins, ScanListsEveryBrokenLibraryAsRejected) {
  PluginHost host = quietHost();
  std::vector<fs::path> dirs;
  for (const char* name : {"no_manifest", "abi_major", "fingerprint_mismatch"}) {
    dirs.push_back(negativeLib(name).parent_path());
  }
  host.setSearchPaths(dirs);
  ASSERT_TRUE(host.scan().isOk());
  EXPECT_TRUE(host.plugins().empty());
  EXPECT_EQ(host.rejected().size(), 3u);
  auto found = host.find("abi_major");
  ASSERT_FALSE(found.hasValue());
  EXPECT_NE(found.status().message().find("rejected:"), std::string::npos);
}

}  // namespace
