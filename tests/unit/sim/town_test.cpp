// Procedural town: every class present, curbs raised, connected roads, seeded determinism and a
// clear error for a negative lane count.
#include <gtest/gtest.h>

#include <set>

#include "orfield/sim/town.hpp"

namespace {

using namespace orfield::sim;

TownParams small() {
  TownParams p;
  p.size_m = 200;
  p.block_m = 60;
  return p;
}

TEST(Town, HasEverySemanticClassOfTheStreetScene) {
  auto town = buildTown(small(), 7);
  ASSERT_TRUE(town) << town.status().message();
  std::set<std::uint16_t> labels(town->mesh.labels.begin(), town->mesh.labels.end());
  for (std::uint16_t l :
       {label::kRoad, label::kSidewalk, label::kTerrain, label::kBuilding, label::kVegetation,
        label::kTrunk, label::kPole, label::kCar, label::kParking}) {
    EXPECT_TRUE(labels.count(l)) << "class " << l << " missing";
  }
  EXPECT_EQ(town->mesh.labels.size(), town->mesh.triangles.size());
  EXPECT_GE(town->roads.size(), 10u);
}

TEST(Town, SidewalksSitACurbAboveTheRoad) {
  auto town = buildTown(small(), 3);
  ASSERT_TRUE(town);
  // Find a road cell next to a sidewalk cell and compare the mesh heights of the two.
  const auto& t = *town;
  const double cell = t.params.ground_cell_m;
  int found = 0;
  auto lab = [&](int r, int c) {
    return t.ground_label[static_cast<std::size_t>(r) * t.raster_w + c];
  };
  for (int r = 2; r < t.raster_h - 3 && found < 20; ++r) {
    for (int c = 2; c < t.raster_w - 4 && found < 20; ++c) {
      bool ok = true;
      for (int rr = r - 1; rr <= r; ++rr) {
        ok = ok && lab(rr, c - 1) == label::kRoad && lab(rr, c) == label::kRoad &&
             lab(rr, c + 2) == label::kSidewalk && lab(rr, c + 3) == label::kSidewalk;
      }
      if (!ok) continue;
      const int vw = t.raster_w + 1;
      const float z_road = t.mesh.vertices[static_cast<std::size_t>(r * vw + c)].z();
      const float z_walk = t.mesh.vertices[static_cast<std::size_t>(r * vw + c + 3)].z();
      EXPECT_NEAR(z_walk - z_road, t.params.curb_height_m, 0.05);
      ++found;
    }
  }
  (void)cell;
  EXPECT_GT(found, 0);
}

TEST(Town, SameSeedSameTownOtherSeedOtherTown) {
  auto a = buildTown(small(), 11), b = buildTown(small(), 11), c = buildTown(small(), 12);
  ASSERT_TRUE(a && b && c);
  EXPECT_EQ(a->mesh.triangles.size(), b->mesh.triangles.size());
  EXPECT_EQ(a->junctions[5], b->junctions[5]);
  EXPECT_NE(a->junctions[5], c->junctions[5]);
}

TEST(Town, RejectsANegativeLaneCountNamingTheKey) {
  YAML::Node n = YAML::Load("{lanes_min: -1}");
  auto p = townParamsFromYaml(n, "configs/sim/bad.yaml");
  ASSERT_FALSE(p);
  EXPECT_NE(p.status().message().find("configs/sim/bad.yaml"), std::string::npos);
  EXPECT_NE(p.status().message().find("town.lanes_min = -1"), std::string::npos)
      << p.status().message();
  auto unknown = townParamsFromYaml(YAML::Load("{lane_count: 2}"), "x.yaml");
  ASSERT_FALSE(unknown);
  EXPECT_NE(unknown.status().message().find("unknown key town.lane_count"), std::string::npos);
}

TEST(Town, RoadGraphHasOneWayPerRoadWithLanes) {
  auto town = buildTown(small(), 5);
  ASSERT_TRUE(town);
  const auto g = town->toRoadGraph(48.98, 8.39);
  ASSERT_EQ(g.ways.size(), town->roads.size());
  for (const auto& w : g.ways) {
    EXPECT_GE(w.lanes, 1);
    EXPECT_GE(w.nodes.size(), 2u);
  }
}

}  // namespace
