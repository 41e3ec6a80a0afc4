// Behaviour of the `nearest` field source (Ne.), loaded through the plugin host.
#include "test_support/scenes.hpp"

namespace {

using orfield_test::angleDeg;

TEST(NearestField, FollowsTheNearestRouteSegment) {
  orfield_test::LoadedSources loaded;
  auto src = orfield_test::loadField(&loaded, FIELD_PLUGIN_DIR, "Ne", "nearest");
  ASSERT_TRUE(src);
  // Straight ahead to x = 5, then to the left (+y).
  auto obs = orfield_test::makeScene([](double, double) { return true; },
                                     {{-10.0, 0.0}, {5.0, 0.0}, {5.0, 15.0}});
  orfield::core::OrField f;
  ASSERT_TRUE(src->compute(obs, &f).isOk());
  ASSERT_TRUE(f.validate().isOk());
  const auto& g = obs.geometry;
  EXPECT_LT(angleDeg(f.at(g.cellOf({-5.0, -2.0})), {1.0, 0.0}), 1.0);  // beside the first leg
  EXPECT_LT(angleDeg(f.at(g.cellOf({7.0, 10.0})), {0.0, 1.0}), 1.0);   // beside the second leg
  EXPECT_NEAR(f.strength(g.cellOf({-5.0, -2.0})), 1.0f, 1e-5f);
}

TEST(NearestField, FailsClearlyWithoutARoute) {
  orfield_test::LoadedSources loaded;
  auto src = orfield_test::loadField(&loaded, FIELD_PLUGIN_DIR, "Ne", "nearest");
  ASSERT_TRUE(src);
  auto obs = orfield_test::makeScene([](double, double) { return true; }, {});
  orfield::core::OrField f;
  const auto st = src->compute(obs, &f);
  EXPECT_EQ(st.code(), orfield::core::StatusCode::kFailedPrecondition);
  EXPECT_NE(st.message().find("route"), std::string::npos);
}

}  // namespace
