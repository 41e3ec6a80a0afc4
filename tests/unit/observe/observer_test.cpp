// The observer: configuration errors name the key; a frame with a route gives a route window,
// a curve and the initial field; scan selection and label votes follow the paper.
#include <gtest/gtest.h>

#include "orfield/observe/observer.hpp"

namespace {

using namespace orfield::observe;

TEST(Observer, RejectsUnknownKeysAndValuesByName) {
  auto a = ObserverParams::fromYaml(YAML::Load("{resolutoin_m: 0.2}"));
  ASSERT_FALSE(a.hasValue());
  EXPECT_NE(a.status().message().find("resolutoin_m"), std::string::npos);
  auto b = ObserverParams::fromYaml(YAML::Load("{curve: bspline}"));
  ASSERT_FALSE(b.hasValue());
  EXPECT_NE(b.status().message().find("bspline"), std::string::npos);
  auto c = ObserverParams::fromYaml(YAML::Load("{resolution_m: 0.32, rows: 200, cols: 200}"));
  ASSERT_TRUE(c.hasValue());
  EXPECT_EQ(c->bev.geometry.rows, 200);
}

TEST(Observer, BuildsRouteWindowCurveAndInitialField) {
  ObserverParams p;
  p.bev.geometry = orfield::core::GridGeometry::centred(0.32, 200, 200);
  Observer observer(p);
  auto frame = std::make_shared<orfield::core::Frame>();
  auto route = std::make_shared<orfield::core::Path>();
  for (double s = -50; s <= 100; s += 0.5) route->points.push_back({100.0 + s, 50.0});
  frame->route = route;
  frame->pose = orfield::core::toPose3({100.0, 50.0, 0.0});
  frame->cloud.points.push_back({1.f, 1.f, -1.7f, 0.5f});
  auto obs = observer.observe(frame);
  ASSERT_TRUE(obs.hasValue()) << obs.status().message();
  ASSERT_GE(obs->route_window.size(), 2u);
  EXPECT_NEAR(obs->route_window.points.front().x(), -32.0, 0.6);
  EXPECT_NEAR(obs->route_window.points.back().x(), 32.0, 0.6);
  ASSERT_TRUE(obs->initial_field && obs->distance_map);
  EXPECT_NEAR(obs->initial_field->at(p.bev.geometry.egoCell()).x(), 1.0, 1e-5);
  EXPECT_FALSE(obs->free_space);  // labels source, but the scan has no labels
}

TEST(Observer, SelectsScansLikeThePaperAndVotesLabels) {
  EXPECT_EQ(selectScanIndices(1, 0), (std::vector<std::size_t>{0}));
  EXPECT_EQ(selectScanIndices(15, 6), (std::vector<std::size_t>{2, 4, 6, 8, 10, 12, 14}));
  const auto g = orfield::core::GridGeometry::centred(1.0, 1, 3);
  orfield::core::Grid<std::uint16_t> a(g, 0), b(g, 0), c(g, 0);
  a.at(0, 0) = 40, b.at(0, 0) = 48, c.at(0, 0) = 48;
  a.at(0, 1) = 40;
  const auto v = voteLabels({a, b, c});
  EXPECT_EQ(v.at(0, 0), 48);
  EXPECT_EQ(v.at(0, 1), 40);  // zeros do not vote
  EXPECT_EQ(v.at(0, 2), 0);
}

}  // namespace
