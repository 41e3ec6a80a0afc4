#include "orfield/plugin/build_fingerprint.hpp"

#include <gtest/gtest.h>

namespace orfield::plugin {
namespace {

TEST(BuildFingerprint, HostFingerprintNamesEveryAbiFact) {
  const auto fp = parseFingerprint(hostBuildFingerprint());
  EXPECT_EQ(fp.at("cxx11_abi"), "1");
  EXPECT_EQ(fp.at("eigen"), "3.4.0");
  EXPECT_EQ(fp.at("boost"), "1.74.0");
  EXPECT_EQ(fp.at("eigen_max_align_bytes"), "16") << "built for the native CPU?";
  EXPECT_TRUE(fp.count("compiler"));
  EXPECT_TRUE(fp.count("build"));
}

TEST(BuildFingerprint, AbiFactsConflictButBuildTypeAndCompilerMinorOnlyWarn) {
  const std::string host =
      "compiler=gcc-12.2.0;cxx11_abi=1;eigen=3.4.0;eigen_max_align_bytes=16;boost=1.74.0;build="
      "release";
  EXPECT_TRUE(compareFingerprints(host, host).conflicts.empty());
  const auto minor = compareFingerprints(host,
                                         "compiler=gcc-12.3.0;cxx11_abi=1;eigen=3.4.0;eigen_max_"
                                         "align_bytes=16;boost=1.74.0;build=debug");
  EXPECT_TRUE(minor.conflicts.empty());
  EXPECT_EQ(minor.warnings.size(), 2u);
  const auto bad = compareFingerprints(
      host, "compiler=gcc-13.1.0;cxx11_abi=0;eigen=3.4.0;eigen_max_align_bytes=32;build=release");
  ASSERT_EQ(bad.conflicts.size(), 4u);
  EXPECT_EQ(bad.conflicts[0], "compiler: host gcc-12.2.0, plugin gcc-13.1.0");
  EXPECT_EQ(bad.conflicts[3], "boost: host 1.74.0, plugin <missing>");
}

}  // namespace
}  // namespace orfield::plugin
