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

namespace orfield::sim {
namespace {

TEST(Town, ARoundaboutIsAOneWayRingOfRoadAroundAnIsland) {
  TownParams p = small();
  p.size_m = 240.0;
  p.block_m = 60.0;
  p.edge_drop_probability = 0.0;  // every inner junction is an X: always eligible
  p.roundabouts = 1;
  p.roundabout_radius_m = 12.0;
  auto town = buildTown(p, 4);
  ASSERT_TRUE(town.hasValue()) << town.status().message();
  // The ring: one-way roads whose points all lie on one circle of the radius.
  std::vector<const TownRoad*> ring;
  for (const TownRoad& r : town->roads) {
    if (r.lanes_backward != 0 || r.centreline.size() < 3) continue;
    const Eigen::Vector2d a = r.centreline.points.front(), b = r.centreline.points.back();
    const Eigen::Vector2d m = r.centreline.points[r.centreline.size() / 2];
    // centre of the circle through a, m, b
    const Eigen::Vector2d ab = b - a, am = m - a;
    const double d = 2.0 * (ab.x() * am.y() - ab.y() * am.x());
    if (std::abs(d) < 1e-9) continue;
    const Eigen::Vector2d c =
        a + Eigen::Vector2d(am.y() * ab.squaredNorm() - ab.y() * am.squaredNorm(),
                            ab.x() * am.squaredNorm() - am.x() * ab.squaredNorm()) /
                d;
    if (std::abs((a - c).norm() - 12.0) < 0.05) ring.push_back(&r);
  }
  ASSERT_EQ(ring.size(), 4u);  // an X junction: four arcs between four entries
  // Counter-clockwise: the cross product of (point - centre) and the direction is positive.
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (const TownRoad* r : ring) centre += r->centreline.points.front() / 4.0;
  for (const TownRoad* r : ring) {
    const Eigen::Vector2d p0 = r->centreline.points[0], p1 = r->centreline.points[1];
    const Eigen::Vector2d rel = p0 - centre, dir = p1 - p0;
    EXPECT_GT(rel.x() * dir.y() - rel.y() * dir.x(), 0.0);
  }
  // On the ring is road, in the island's middle is not.
  const Eigen::Vector2d on = ring[0]->centreline.points[ring[0]->centreline.size() / 2];
  EXPECT_TRUE(town->drivable(on.x(), on.y()));
  EXPECT_FALSE(town->drivable(centre.x(), centre.y()));
}

TEST(Town, RejectsARoundaboutTooLargeForItsBlock) {
  TownParams p = small();
  p.roundabouts = 1;
  p.roundabout_radius_m = p.block_m;  // > block_m / 3
  auto town = buildTown(p, 4);
  ASSERT_FALSE(town.hasValue());
  EXPECT_NE(town.status().message().find("roundabout_radius_m"), std::string::npos);
}

}  // namespace
}  // namespace orfield::sim
