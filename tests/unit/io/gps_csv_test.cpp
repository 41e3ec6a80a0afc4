// GPS CSV reader: good lines, and lat/lon out of range naming file, line and value.
#include <gtest/gtest.h>

#include "orfield/io/gps_csv.hpp"
#include "test_dir.hpp"

namespace {

TEST(GpsCsv, ReadsTimeLatLonAlt) {
  auto dir = orfield_test::freshDir("gps");
  orfield_test::writeText(dir / "t.csv",
                          "1317.5,48.98,8.39,116.3,0.0\n1318.0,48.99,8.40,116.0,0.0\n");
  auto gps = orfield::io::readGpsCsv(dir / "t.csv");
  ASSERT_TRUE(gps) << gps.status().message();
  ASSERT_EQ(gps->size(), 2u);
  EXPECT_DOUBLE_EQ((*gps)[1].lat_deg, 48.99);
  EXPECT_DOUBLE_EQ((*gps)[0].time_s, 1317.5);
  std::filesystem::remove_all(dir);
}

TEST(GpsCsv, RejectsALatitudeOutOfRange) {
  auto dir = orfield_test::freshDir("gps");
  orfield_test::writeText(dir / "bad.csv", "0,48.98,8.39,0,0\n0,98.5,8.39,0,0\n");
  auto gps = orfield::io::readGpsCsv(dir / "bad.csv");
  ASSERT_FALSE(gps);
  EXPECT_NE(gps.status().message().find("bad.csv:2: latitude 98.5"), std::string::npos)
      << gps.status().message();
  std::filesystem::remove_all(dir);
}

TEST(GpsCsv, RejectsAnEmptyFile) {
  auto dir = orfield_test::freshDir("gps");
  orfield_test::writeText(dir / "empty.csv", "");
  EXPECT_FALSE(orfield::io::readGpsCsv(dir / "empty.csv"));
  std::filesystem::remove_all(dir);
}

}  // namespace
