#include "orfield/io/atomic_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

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

}  // namespace
}  // namespace orfield::io
