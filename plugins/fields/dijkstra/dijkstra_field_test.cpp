// Behaviour of the `dijkstra` field source (Di. / Di.'), loaded through the plugin host.
#include "test_support/scenes.hpp"

namespace {

using orfield_test::angleDeg;

class DijkstraField : public orfield_test::FieldSourceTest {};

TEST_F(DijkstraField, PointsAlongACorridorToTheTarget) {
  auto src = load("Di", "dijkstra");
  ASSERT_TRUE(src);
  auto obs = orfield_test::corridorScene();
  orfield::core::OrField f;
  ASSERT_TRUE(compute(src.get(), obs, &f));
  for (double x = -10; x <= 8; x += 2) {
    EXPECT_LT(angleDeg(f.at(obs.geometry.cellOf({x, 0.0})), {1.0, 0.0}), 1.0) << x;
  }
  // Outside the corridor the field points back in.
  EXPECT_LT(angleDeg(f.at(obs.geometry.cellOf({0.0, 8.0})), {0.0, -1.0}), 10.0);
  EXPECT_LT(angleDeg(f.at(obs.geometry.cellOf({0.0, -8.0})), {0.0, 1.0}), 10.0);
}

TEST_F(DijkstraField, TurnsLeftAtATJunctionWhenTheTargetIsLeft) {
  auto src = load("Di", "dijkstra");
  ASSERT_TRUE(src);
  auto obs = orfield_test::tJunctionScene();
  orfield::core::OrField f;
  ASSERT_TRUE(compute(src.get(), obs, &f));
  const Eigen::Vector2f in_cross = f.at(obs.geometry.cellOf({11.0, 6.0}));
  EXPECT_LT(angleDeg(in_cross, {0.0, 1.0}), 1.0);
  const Eigen::Vector2f right_arm = f.at(obs.geometry.cellOf({11.0, -6.0}));
  EXPECT_LT(angleDeg(right_arm, {0.0, 1.0}), 1.0);  // come back across the junction
}

TEST_F(DijkstraField, FullObservationNeedsTheOracleFreeSpace) {
  YAML::Node params;
  params["observation"] = "full";
  auto src = load("Di_full", "dijkstra", params);
  ASSERT_TRUE(src);
  auto obs = orfield_test::corridorScene();
  obs.full_free_space.reset();
  orfield::core::OrField f;
  const auto st = src->compute(obs, &f);
  EXPECT_EQ(st.code(), orfield::core::StatusCode::kFailedPrecondition);
  EXPECT_NE(st.message().find("full"), std::string::npos);
}

}  // namespace
