#include "orfield/pipeline/records/run_folder.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

namespace orfield::pipeline {
namespace {

TEST(RunFolder, CreatesTimestampedFoldersAndRepointsLatest) {
  const auto base =
      std::filesystem::path(::testing::TempDir()) / ("orfield_runs_" + std::to_string(::getpid()));
  auto a = createRunFolder(base, "demo");
  auto b = createRunFolder(base, "demo");
  ASSERT_TRUE(a.hasValue()) << a.status().message();
  ASSERT_TRUE(b.hasValue()) << b.status().message();
  EXPECT_NE(*a, *b);
  EXPECT_TRUE(std::filesystem::is_directory(*a));
  EXPECT_NE(a->filename().string().find("_demo"), std::string::npos);
  ASSERT_TRUE(std::filesystem::is_symlink(base / "latest"));
  EXPECT_EQ(std::filesystem::read_symlink(base / "latest"), b->filename());
}

}  // namespace
}  // namespace orfield::pipeline
