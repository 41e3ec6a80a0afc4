// Behaviour of the `gradient` field source (Gr. / Gr.'), loaded through the plugin host.
#include "test_support/scenes.hpp"

namespace {

using orfield_test::angleDeg;

class GradientField : public orfield_test::FieldSourceTest {
 protected:
  std::shared_ptr<orfield::plugin::FieldSource> gradient() { return load("Gr", "gradient"); }
};

TEST_F(GradientField, IsParallelToTheCorridorWallsAndPointsToTheTarget) {
  auto src = gradient();
  ASSERT_TRUE(src);
  auto obs = orfield_test::corridorScene();
  orfield::core::OrField f;
  ASSERT_TRUE(compute(src.get(), obs, &f));
  for (double x = -10; x <= 6; x += 2) {
    for (double y : {-2.0, -1.0, 0.0, 1.0, 2.0}) {
      EXPECT_LT(angleDeg(f.at(obs.geometry.cellOf({x, y})), {1.0, 0.0}), 2.0) << x << " " << y;
    }
  }
}

TEST_F(GradientField, PointsBackIntoFreeSpaceOutsideIt) {
  auto src = gradient();
  ASSERT_TRUE(src);
  auto obs = orfield_test::corridorScene();
  orfield::core::OrField f;
  ASSERT_TRUE(compute(src.get(), obs, &f));
  for (double x : {-8.0, 0.0, 8.0}) {
    EXPECT_LT(angleDeg(f.at(obs.geometry.cellOf({x, 6.0})), {0.0, -1.0}), 5.0);
    EXPECT_LT(angleDeg(f.at(obs.geometry.cellOf({x, -6.0})), {0.0, 1.0}), 5.0);
  }
}

TEST_F(GradientField, TurnsLeftAtATJunctionAndTheSignFollowsTheTarget) {
  auto src = gradient();
  ASSERT_TRUE(src);
  auto left = orfield_test::tJunctionScene();
  orfield::core::OrField f;
  ASSERT_TRUE(compute(src.get(), left, &f));
  EXPECT_LT(angleDeg(f.at(left.geometry.cellOf({11.0, 8.0})), {0.0, 1.0}), 5.0);
  EXPECT_LT(angleDeg(f.at(left.geometry.cellOf({11.0, -8.0})), {0.0, 1.0}), 5.0);
  EXPECT_LT(angleDeg(f.at(left.geometry.cellOf({-6.0, 1.0})), {1.0, 0.0}), 5.0);
  // The same roads with the target on the right: the cross-road field flips its sign.
  auto right = orfield_test::tJunctionScene();
  right.route_window.points = {{-10.0, 0.0}, {0.0, 0.0}, {11.0, 0.0}, {11.0, -15.0}};
  orfield::core::OrField g;
  ASSERT_TRUE(compute(src.get(), right, &g));
  EXPECT_LT(angleDeg(g.at(right.geometry.cellOf({11.0, 8.0})), {0.0, -1.0}), 5.0);
  EXPECT_LT(angleDeg(g.at(right.geometry.cellOf({11.0, -8.0})), {0.0, -1.0}), 5.0);
}

TEST_F(GradientField, RotatingTheInputsRotatesTheField) {
  auto src = gradient();
  ASSERT_TRUE(src);
  auto inside = [](double x, double y) {
    return (std::abs(y) <= 3.0 && x <= 14.0) || std::abs(x - 11.0) <= 3.0;
  };
  auto a = orfield_test::makeScene(inside, {{-10.0, 0.0}, {11.0, 0.0}, {11.0, 15.0}});
  // The scene turned by +90 deg: (x, y) -> (-y, x).
  auto b = orfield_test::makeScene([&](double x, double y) { return inside(y, -x); },
                                   {{0.0, -10.0}, {0.0, 11.0}, {-15.0, 11.0}});
  orfield::core::OrField fa, fb;
  ASSERT_TRUE(compute(src.get(), a, &fa));
  ASSERT_TRUE(compute(src.get(), b, &fb));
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
