// Velodyne .bin and .label readers: round trip, truncated files, NaN points, label mismatch.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "orfield/io/kitti_scan.hpp"
#include "test_dir.hpp"

namespace {

using orfield::core::PointCloud;
using orfield::core::StatusCode;

PointCloud threePoints() {
  PointCloud c;
  c.points = {{1.f, 2.f, 3.f, 0.5f}, {-4.f, 5.f, -0.5f, 0.1f}, {10.f, 0.f, 1.f, 1.f}};
  c.labels = {40u, 50u | (7u << 16), 10u};
  return c;
}

TEST(VelodyneBin, RoundTripsPointsAndLabels) {
  auto dir = orfield_test::freshDir("bin");
  const PointCloud c = threePoints();
  orfield_test::writeText(dir / "a.bin", orfield::io::encodeVelodyneBin(c));
  orfield_test::writeText(dir / "a.label", orfield::io::encodeLabels(c));
  auto read = orfield::io::readScanWithLabels(dir / "a.bin", dir / "a.label");
  ASSERT_TRUE(read) << read.status().message();
  ASSERT_EQ(read->size(), 3u);
  EXPECT_FLOAT_EQ(read->points[1].x, -4.f);
  EXPECT_FLOAT_EQ(read->points[2].intensity, 1.f);
  EXPECT_EQ(PointCloud::semanticClass(read->labels[1]), 50u);
  EXPECT_EQ(read->labels[1] >> 16, 7u);
  std::filesystem::remove_all(dir);
}

TEST(VelodyneBin, RejectsATruncatedFileNamingItAndItsSize) {
  auto dir = orfield_test::freshDir("bin");
  std::string bytes = orfield::io::encodeVelodyneBin(threePoints());
  bytes.resize(bytes.size() - 5);
  orfield_test::writeText(dir / "cut.bin", bytes);
  auto read = orfield::io::readVelodyneBin(dir / "cut.bin");
  ASSERT_FALSE(read);
  EXPECT_EQ(read.status().code(), StatusCode::kParseError);
  EXPECT_NE(read.status().message().find("cut.bin"), std::string::npos);
  EXPECT_NE(read.status().message().find("43 bytes"), std::string::npos);
  std::filesystem::remove_all(dir);
}

// Issue 16 item 7: a huge .bin was allocated whole (`render` aborted on std::bad_alloc).
TEST(VelodyneBin, RejectsAFileOfMoreThanTheMaxPointsBeforeAllocating) {
  auto dir = orfield_test::freshDir("bin");
  const auto file = dir / "huge.bin";
  std::ofstream(file, std::ios::binary).put('\0');
  // Sparse: 160 MB plus one point of holes, no disk used.
  std::filesystem::resize_file(file, (orfield::io::kMaxScanPoints + 1) * 16);
  auto cloud = orfield::io::readVelodyneBin(file);
  ASSERT_FALSE(cloud);
  EXPECT_NE(cloud.status().message().find("huge.bin"), std::string::npos)
      << cloud.status().message();
  EXPECT_NE(cloud.status().message().find("10000001 points, more than the 10000000"),
            std::string::npos)
      << cloud.status().message();
  const std::string bytes((orfield::io::kMaxScanPoints + 1) * 16, '\0');
  EXPECT_FALSE(orfield::io::parseVelodyneBin(bytes, "in memory"));
  std::filesystem::remove_all(dir);
}

TEST(VelodyneBin, DropsAndCountsNonFinitePointsWithTheirLabels) {
  auto dir = orfield_test::freshDir("bin");
  PointCloud c = threePoints();
  c.points[0].y = std::numeric_limits<float>::quiet_NaN();
  c.points[2].z = std::numeric_limits<float>::infinity();
  orfield_test::writeText(dir / "n.bin", orfield::io::encodeVelodyneBin(c));
  orfield_test::writeText(dir / "n.label", orfield::io::encodeLabels(c));
  orfield::io::ScanReadStats stats;
  auto read = orfield::io::readScanWithLabels(dir / "n.bin", dir / "n.label", &stats);
  ASSERT_TRUE(read) << read.status().message();
  EXPECT_EQ(stats.points_in_file, 3u);
  EXPECT_EQ(stats.dropped_nonfinite, 2u);
  ASSERT_EQ(read->size(), 1u);
  EXPECT_FLOAT_EQ(read->points[0].x, -4.f);
  EXPECT_EQ(PointCloud::semanticClass(read->labels[0]), 50u);
  std::filesystem::remove_all(dir);
}

TEST(VelodyneBin, RejectsALabelCountThatDoesNotMatchTheScan) {
  auto dir = orfield_test::freshDir("bin");
  PointCloud c = threePoints();
  orfield_test::writeText(dir / "s.bin", orfield::io::encodeVelodyneBin(c));
  c.labels.pop_back();
  orfield_test::writeText(dir / "s.label", orfield::io::encodeLabels(c));
  auto read = orfield::io::readScanWithLabels(dir / "s.bin", dir / "s.label");
  ASSERT_FALSE(read);
  EXPECT_NE(read.status().message().find("s.label has 2 labels but the scan has 3 points"),
            std::string::npos)
      << read.status().message();
  std::filesystem::remove_all(dir);
}

TEST(VelodyneBin, ReportsAMissingFileAsNotFound) {
  auto read = orfield::io::readVelodyneBin("/nonexistent/000000.bin");
  ASSERT_FALSE(read);
  EXPECT_EQ(read.status().code(), StatusCode::kNotFound);
}

}  // namespace
