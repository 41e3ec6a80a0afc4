// The shared parts of the free-space field sources: parameters, free-space choice, route target,
// post-step.
#include "orfield/observe/field_source_common.hpp"

#include <gtest/gtest.h>

#include "orfield/observe/field_builders.hpp"

namespace {

using orfield::core::StatusCode;
using orfield::observe::FreeSpaceFieldParams;

orfield::core::Observation scene() {
  orfield::core::Observation obs;
  obs.geometry = orfield::core::GridGeometry::centred(1.0, 20, 20);
  orfield::core::Grid<std::uint8_t> free(obs.geometry, 0);
  for (int c = 0; c < 20; ++c) free.at(10, c) = 1;
  obs.free_space = free;
  obs.route_window.points = {{0.0, 0.0}, {5.0, 3.0}};
  return obs;
}

TEST(FieldSourceCommon, ConfigureReadsAndValidatesTheSharedParameters) {
  YAML::Node params;
  params["observation"] = "full";
  params["uniform_filter_size"] = 5;
  FreeSpaceFieldParams p;
  ASSERT_TRUE(p.configure(params).isOk());
  EXPECT_TRUE(p.full());
  EXPECT_EQ(p.uniform_filter_size, 5);
  params["observation"] = "oracle";
  const auto bad = p.configure(params);
  EXPECT_EQ(bad.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(bad.message().find("partial, full"), std::string::npos);
  params["observation"] = "partial";
  params["uniform_filter_size"] = 4;
  EXPECT_NE(p.configure(params).message().find("odd"), std::string::npos);
}

TEST(FieldSourceCommon, PicksThePartialOrTheFullFreeSpace) {
  auto obs = scene();
  FreeSpaceFieldParams p;
  EXPECT_EQ(p.freeSpace(obs), &*obs.free_space);
  p.observation = "full";
  EXPECT_EQ(p.freeSpace(obs), nullptr);
  const auto missing = p.requireFreeSpace(obs, "gradient");
  ASSERT_FALSE(missing.hasValue());
  EXPECT_EQ(missing.status().code(), StatusCode::kFailedPrecondition);
  EXPECT_NE(missing.status().message().find(
                "gradient: the observation has no full-observation free space (needs the "
                "driver's ground truth"),
            std::string::npos)
      << missing.status().message();
  p.observation = "partial";
  auto no_free = scene();
  no_free.free_space.reset();
  const auto none = p.requireFreeSpace(no_free, "gradient");
  ASSERT_FALSE(none.hasValue());
  EXPECT_NE(none.status().message().find("labels (needs scans with semantic labels"),
            std::string::npos)
      << "a labels setting on unlabelled scans must point at geometric";
  EXPECT_NE(none.status().message().find("or geometric (any scan)"), std::string::npos);
  p.observation = "full";
  obs.full_free_space = obs.free_space;
  ASSERT_TRUE(p.requireFreeSpace(obs, "gradient").hasValue());
  EXPECT_EQ(*p.requireFreeSpace(obs, "gradient"), &*obs.full_free_space);
}

TEST(FieldSourceCommon, RouteTargetIsTheFreeCellNearestTheRouteEnd) {
  auto obs = scene();
  const auto t = orfield::observe::routeTarget(obs, *obs.free_space, "dijkstra");
  ASSERT_TRUE(t.hasValue());
  EXPECT_EQ(*t,
            orfield::observe::nearestFreeCell(*obs.free_space, obs.geometry.cellOf({5.0, 3.0})));
  obs.route_window.points.clear();
  EXPECT_EQ(orfield::observe::routeTarget(obs, *obs.free_space, "dijkstra").status().message(),
            "dijkstra: the observation has no route window");
  obs.route_window.points = {{0.0, 0.0}};
  const orfield::core::Grid<std::uint8_t> none(obs.geometry, 0);
  EXPECT_EQ(orfield::observe::routeTarget(obs, none, "dijkstra").status().message(),
            "dijkstra: the free space is empty");
}

TEST(FieldSourceCommon, PostProcessIsTheUniformFilter) {
  const auto obs = scene();
  orfield::core::OrField a = orfield::observe::dijkstraField(*obs.free_space, {{10, 3}}, true);
  orfield::core::OrField b = a;
  FreeSpaceFieldParams p;
  p.uniform_filter_size = 3;
  p.postProcess(&a);
  orfield::observe::uniformFilter(&b, 3);
  EXPECT_EQ(a.vectors().values(), b.vectors().values());
}

}  // namespace
