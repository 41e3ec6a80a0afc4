// LocalEnu: metres east/north of the anchor, round trip, and anchors outside the WGS-84 ranges.
#include <gtest/gtest.h>

#include "orfield/geo/enu.hpp"

namespace {

TEST(LocalEnu, OneThousandthDegreeNorthIsAbout111Metres) {
  auto enu = orfield::geo::LocalEnu::create(48.98, 8.39);
  ASSERT_TRUE(enu) << enu.status().message();
  const Eigen::Vector2d p = enu->toXY(48.981, 8.39);
  EXPECT_NEAR(p.x(), 0.0, 1e-6);
  EXPECT_NEAR(p.y(), 111.2, 0.2);
  const Eigen::Vector2d e = enu->toXY(48.98, 8.391);
  EXPECT_NEAR(e.x(), 73.2, 0.2);  // 111.3 km * cos(48.98 deg) per degree of longitude
}

TEST(LocalEnu, ReverseUndoesForward) {
  auto enu = orfield::geo::LocalEnu::create(43.73, 7.42);
  ASSERT_TRUE(enu);
  const Eigen::Vector3d lla = enu->reverse(250.0, -120.0);
  const Eigen::Vector2d back = enu->toXY(lla.x(), lla.y());
  EXPECT_NEAR(back.x(), 250.0, 1e-6);
  EXPECT_NEAR(back.y(), -120.0, 1e-6);
}

TEST(LocalEnu, RejectsLatitudeAndLongitudeOutOfRange) {
  auto bad_lat = orfield::geo::LocalEnu::create(91.0, 8.0);
  ASSERT_FALSE(bad_lat);
  EXPECT_NE(bad_lat.status().message().find("latitude 91"), std::string::npos);
  auto bad_lon = orfield::geo::LocalEnu::create(48.0, -200.0);
  ASSERT_FALSE(bad_lon);
  EXPECT_NE(bad_lon.status().message().find("longitude -200"), std::string::npos);
}

}  // namespace
