// Behaviour of the `gradient` field source (Gr. / Gr.'), loaded through the plugin host.
#include "test_support/scenes.hpp"

namespace {

using orfield_test::angleDeg;

std::shared_ptr<orfield::plugin::FieldSource> gradient(orfield_test::LoadedSources* loaded) {
  return orfield_test::loadField(loaded, FIELD_PLUGIN_DIR, "Gr", "gradient");
}

TEST(GradientField, IsParallelToTheCorridorWallsAndPointsToTheTarget) {
  orfield_test::LoadedSources loaded;
  auto src = gradient(&loaded);
  ASSERT_TRUE(src);
  auto obs = orfield_test::corridorScene();
  orfield::core::OrField f;
  ASSERT_TRUE(src->compute(obs, &f).isOk());
  ASSERT_TRUE(f.validate().isOk());
  for (double x = -10; x <= 6; x += 2) {
    for (double y : {-2.0, -1.0, 0.0, 1.0, 2.0}) {
      EXPECT_LT(angleDeg(f.at(obs.geometry.cellOf({x, y})), {1.0, 0.0}), 2.0) << x << " " << y;
    }
  }
}

TEST(GradientField, PointsBackIntoFreeSpaceOutsideIt) {
  orfield_test::LoadedSources loaded;
  auto src = gradient(&loaded);
  ASSERT_TRUE(src);
  auto obs = orfield_test::corridorScene();
  orfield::core::OrField f;
  ASSERT_TRUE(src->compute(obs, &f).isOk());
  for (double x : {-8.0, 0.0, 8.0}) {
    EXPECT_LT(angleDeg(f.at(obs.geometry.cellOf({x, 6.0})), {0.0, -1.0}), 5.0);
    EXPECT_LT(angleDeg(f.at(obs.geometry.cellOf({x, -6.0})), {0.0, 1.0}), 5.0);
  }
}

TEST(GradientField, TurnsLeftAtATJunctionAndTheSignFollowsTheTarget) {
  orfield_test::LoadedSources loaded;
  auto src = gradient(&loaded);
  ASSERT_TRUE(src);
  auto left = orfield_test::tJunctionScene();
  orfield::core::OrField f;
  ASSERT_TRUE(src->compute(left, &f).isOk());
  EXPECT_LT(angleDeg(f.at(left.geometry.cellOf({11.0, 8.0})), {0.0, 1.0}), 5.0);
  EXPECT_LT(angleDeg(f.at(left.geometry.cellOf({11.0, -8.0})), {0.0, 1.0}), 5.0);
  EXPECT_LT(angleDeg(f.at(left.geometry.cellOf({-6.0, 1.0})), {1.0, 0.0}), 5.0);
  // The same roads with the target on the right: the cross-road field flips its sign.
  auto right = orfield_test::tJunctionScene();
  right.route_window.points = {{-10.0, 0.0}, {0.0, 0.0}, {11.0, 0.0}, {11.0, -15.0}};
  orfield::core::OrField g;
  ASSERT_TRUE(src->compute(right, &g).isOk());
  EXPECT_LT(angleDeg(g.at(right.geometry.cellOf({11.0, 8.0})), {0.0, -1.0}), 5.0);
  EXPECT_LT(angleDeg(g.at(right.geometry.cellOf({11.0, -8.0})), {0.0, -1.0}), 5.0);
}

TEST(GradientField, RotatingTheInputsRotatesTheField) {
  orfield_test::LoadedSources loaded;
  auto src = gradient(&loaded);
  ASSERT_TRUE(src);
  auto inside = [](double x, double y) {
    return (std::abs(y) <= 3.0 && x <= 14.0) || std::abs(x - 11.0) <= 3.0;
  };
  auto a = orfield_test::makeScene(inside, {{-10.0, 0.0}, {11.0, 0.0}, {11.0, 15.0}});
  // The scene turned by +90 deg: (x, y) -> (-y, x).
  auto b = orfield_test::makeScene([&](double x, double y) { return inside(y, -x); },
                                   {{0.0, -10.0}, {0.0, 11.0}, {-15.0, 11.0}});
  orfield::core::OrField fa, fb;
  ASSERT_TRUE(src->compute(a, &fa).isOk());
  ASSERT_TRUE(src->compute(b, &fb).isOk());
  int agree = 0, total = 0;
  for (double x = -12; x <= 12; x += 1.5) {
    for (double y = -12; y <= 12; y += 1.5) {
      const Eigen::Vector2f va = fa.at(a.geometry.cellOf({x, y}));
      const Eigen::Vector2f vb = fb.at(b.geometry.cellOf({-y, x}));
      ++total;
      if (angleDeg(vb, Eigen::Vector2d(-va.y(), va.x())) < 10.0) ++agree;
    }
  }
  EXPECT_GT(agree, total * 95 / 100) << agree << " / " << total;
}

}  // namespace
