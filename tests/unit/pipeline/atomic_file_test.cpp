#include "orfield/io/atomic_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace orfield::io {
namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(AtomicFile, WritesAndReplacesWithoutLeavingTemporaries) {
  const auto dir = std::filesystem::path(::testing::TempDir()) /
                   ("orfield_atomic_" + std::to_string(::getpid()));
  const auto file = dir / "sub" / "results.csv";
  ASSERT_TRUE(writeFileAtomic(file, "a,b\n").isOk());
  ASSERT_TRUE(writeFileAtomic(file, "c,d\n").isOk());
  EXPECT_EQ(slurp(file), "c,d\n");
  int entries = 0;
  for (const auto& e : std::filesystem::directory_iterator(file.parent_path())) ++entries, (void)e;
  EXPECT_EQ(entries, 1);
}

TEST(AtomicFile, UnwritableTargetIsAnIoErrorNamingThePath) {
  const auto status = writeFileAtomic("/proc/orfield_cannot_write_here/x.txt", "x");
  EXPECT_EQ(status.code(), core::StatusCode::kIoError);
  EXPECT_NE(status.message().find("/proc/orfield_cannot_write_here"), std::string::npos);
}

// The target is a non-empty directory: the rename fails, and the message gives its reason
// (it said "Success", the clean-up's error code, issue 16 item 9).
TEST(AtomicFile, AFailedRenameReportsItsRealReason) {
  const auto dir = std::filesystem::path(::testing::TempDir()) /
                   ("orfield_atomic_rename_" + std::to_string(::getpid()));
  const auto target = dir / "results.csv";
  std::filesystem::create_directories(target / "inside");
  const auto status = writeFileAtomic(target, "x");
  EXPECT_EQ(status.code(), core::StatusCode::kIoError);
  EXPECT_NE(status.message().find("cannot rename"), std::string::npos) << status.message();
  EXPECT_EQ(status.message().find("Success"), std::string::npos) << status.message();
  EXPECT_NE(status.message().find(std::strerror(EISDIR)), std::string::npos) << status.message();
  int entries = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) ++entries, (void)e;
  EXPECT_EQ(entries, 1) << "the temporary file is removed";
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace orfield::io
