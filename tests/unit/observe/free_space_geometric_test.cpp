// Geometric free space (no labels): against the label free space on simulated HDL-64E frames of
// both sim towns (IoU), curbs and slopes on synthetic scenes, degenerate input, and one real
// KITTI 00 scan (skipped without shared/data).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>
#include <random>

#include "orfield/io/kitti_sequence_reader.hpp"
#include "orfield/observe/free_space.hpp"
#include "orfield/sim/ego.hpp"
#include "orfield/sim/lidar.hpp"
#include "orfield/sim/sim_config.hpp"
#include "orfield/sim/town.hpp"

namespace {

using namespace orfield;
using observe::BevParams;
using observe::Mask;

// Free cells within `radius_m` of the ego, as a fraction of the cells there.
double freeFractionNearEgo(const Mask& m, double radius_m) {
  const auto& g = m.geometry();
  const core::CellIndex ego = g.egoCell();
  const int rc = static_cast<int>(radius_m / g.resolution_m);
  int all = 0, free = 0;
  for (int r = ego.row - rc; r <= ego.row + rc; ++r) {
    for (int c = ego.col - rc; c <= ego.col + rc; ++c) {
      if (!g.contains({r, c}) ||
          (r - ego.row) * (r - ego.row) + (c - ego.col) * (c - ego.col) > rc * rc) {
        continue;
      }
      ++all;
      free += m.at(r, c) != 0;
    }
  }
  return all ? static_cast<double>(free) / all : 0.0;
}

double freeArea(const Mask& m) {
  std::size_t n = 0;
  for (std::size_t k = 0; k < m.size(); ++k) n += m.data()[k] != 0;
  return static_cast<double>(n) * m.geometry().resolution_m * m.geometry().resolution_m;
}

// Frames spread over the ego route of a sim config; IoU of the geometric free space against
// freeSpaceFromLabels on the label BEV of the same scan (SemanticKITTI drivable classes).
std::vector<double> simIoUs(const std::string& config, int frames) {
  auto cfg = sim::loadSimConfig(std::filesystem::path(ORFIELD_SOURCE_DIR) / "configs/sim" /
                                (config + ".yaml"));
  EXPECT_TRUE(cfg) << cfg.status().message();
  if (!cfg) return {};
  auto town = sim::buildTown(cfg->town, cfg->seed);
  EXPECT_TRUE(town) << town.status().message();
  auto route = sim::planEgoRoute(*town, cfg->ego, cfg->seed);
  EXPECT_TRUE(route) << route.status().message();
  auto lidar = sim::LidarSimulator::create(*town, cfg->lidar);
  EXPECT_TRUE(lidar) << lidar.status().message();
  if (!town || !route || !lidar) return {};
  const BevParams bev;
  const std::size_t poses = route->poses.size();
  EXPECT_GT(poses, 100u);
  std::vector<double> ious;
  for (int j = 0; j < frames; ++j) {
    const std::size_t i = 20 + (poses - 40) * static_cast<std::size_t>(j) / (frames - 1);
    const core::PointCloud cloud =
        (*lidar)->scan(sim::sensorPose(*town, route->poses[i], cfg->lidar.mount_height_m), i);
    const Mask truth = observe::freeSpaceFromLabels(observe::rasterizeLabels(cloud, bev), {});
    auto geo = observe::geometricFreeSpace(cloud, bev, {});
    EXPECT_TRUE(geo) << geo.status().message();
    if (!geo) continue;
    ious.push_back(observe::maskIoU(*geo, truth));
    std::cout << config << " frame " << i << ": IoU " << ious.back() << ", " << cloud.size()
              << " points\n";
  }
  return ious;
}

void expectSimIoU(const std::string& config) {
  const std::vector<double> ious = simIoUs(config, 5);
  ASSERT_EQ(ious.size(), 5u);
  double mean = 0.0;
  for (double v : ious) {
    mean += v / static_cast<double>(ious.size());
    EXPECT_GE(v, 0.85);
  }
  std::cout << config << ": mean IoU " << mean << " over " << ious.size() << " frames\n";
  EXPECT_GE(mean, 0.90);
}

TEST(GeometricFreeSpace, MatchesTheLabelFreeSpaceOnEuropeanTownFrames) { expectSimIoU("european"); }

TEST(GeometricFreeSpace, MatchesTheLabelFreeSpaceOnSuburbanTownFrames) { expectSimIoU("suburban"); }

// A dense synthetic street on a ground that rises `slope` (fraction) along x, seen from a level
// sensor: road |y| <= 4 m, sidewalks raised `curb` m beyond, a parked car at x = 10, y = 2..4.
core::PointCloud slopedStreet(float slope, float curb) {
  core::PointCloud cloud;
  std::mt19937 rng(3);
  std::normal_distribution<float> noise(0.f, 0.01f);
  const float sensor = 1.73f;
  for (float x = -31.9f; x < 32.f; x += 0.1f) {
    for (float y = -12.f; y <= 12.f; y += 0.1f) {
      const float ground = -sensor + slope * x;
      const bool car = x > 9.f && x < 13.f && y > 2.f && y < 4.f;
      const float z = car ? ground + 1.4f : ground + (std::abs(y) <= 4.f ? 0.f : curb);
      cloud.points.push_back({x, y, z + noise(rng), 0.3f});
    }
  }
  return cloud;
}

TEST(GeometricFreeSpace, CurbSeparatesTheRoadFromTheSidewalk) {
  const BevParams bev;
  auto free = observe::geometricFreeSpace(slopedStreet(0.f, 0.15f), bev, {});
  ASSERT_TRUE(free) << free.status().message();
  const auto& g = bev.geometry;
  EXPECT_EQ(free->at(g.cellOf({0.0, 0.0})), 1);
  EXPECT_EQ(free->at(g.cellOf({25.0, -3.0})), 1);
  EXPECT_EQ(free->at(g.cellOf({-25.0, 3.0})), 1);
  EXPECT_EQ(free->at(g.cellOf({0.0, 6.0})), 0);   // sidewalk
  EXPECT_EQ(free->at(g.cellOf({0.0, -9.0})), 0);  // beyond the sidewalk
  EXPECT_EQ(free->at(g.cellOf({11.0, 3.0})), 0);  // parked car
  // The road band: 8 m x 64 m minus the car.
  EXPECT_NEAR(freeArea(*free), 8.0 * 64.0 - 8.0, 25.0);
}

TEST(GeometricFreeSpace, FollowsARoadThatRisesAwayFromALevelSensor) {
  // 4 % up along x: 1.3 m higher at the front edge than under the sensor.
  const BevParams bev;
  auto free = observe::geometricFreeSpace(slopedStreet(0.04f, 0.15f), bev, {});
  ASSERT_TRUE(free) << free.status().message();
  const auto& g = bev.geometry;
  EXPECT_EQ(free->at(g.cellOf({30.0, 0.0})), 1);
  EXPECT_EQ(free->at(g.cellOf({-30.0, 0.0})), 1);
  EXPECT_EQ(free->at(g.cellOf({28.0, 6.0})), 0);
  EXPECT_EQ(free->at(g.cellOf({-28.0, -6.0})), 0);
  EXPECT_NEAR(freeArea(*free), 8.0 * 64.0 - 8.0, 25.0);
}

TEST(GeometricFreeSpace, WallsAndLowObstaclesBlockTheirCells) {
  core::PointCloud cloud = slopedStreet(0.f, 0.15f);
  // A 0.3 m high box on the road at x = -15 and a wall across it at x = 20.
  for (float x = -16.f; x < -14.f; x += 0.1f) {
    for (float y = -3.f; y < -1.f; y += 0.1f) cloud.points.push_back({x, y, -1.73f + 0.3f, 0.3f});
  }
  for (float y = -4.f; y <= 4.f; y += 0.05f) {
    for (float z = 0.f; z < 2.f; z += 0.1f) cloud.points.push_back({20.f, y, -1.73f + z, 0.3f});
  }
  const BevParams bev;
  auto free = observe::geometricFreeSpace(cloud, bev, {});
  ASSERT_TRUE(free) << free.status().message();
  const auto& g = bev.geometry;
  EXPECT_EQ(free->at(g.cellOf({-15.0, -2.0})), 0);
  EXPECT_EQ(free->at(g.cellOf({-15.0, 2.0})), 1);
  EXPECT_EQ(free->at(g.cellOf({15.0, 0.0})), 1);
  EXPECT_EQ(free->at(g.cellOf({25.0, 0.0})), 0);  // behind the wall: not connected to the ego
}

TEST(GeometricFreeSpace, DegenerateInputGivesAMaskOfTheGrid) {
  BevParams bev;
  // No points: only the padded disc around the ego is free.
  auto empty = observe::geometricFreeSpace({}, bev, {});
  ASSERT_TRUE(empty) << empty.status().message();
  EXPECT_EQ(empty->at(bev.geometry.egoCell()), 1);
  // Padding (20 cells) plus the two fills of 10 cells: a disc of 40 cells (6.4 m).
  EXPECT_NEAR(freeArea(*empty), M_PI * 6.4 * 6.4, 6.0);
  // Non-finite points are dropped.
  core::PointCloud bad;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  bad.points = {{nan, 0.f, 0.f, 0.f}, {1.f, inf, 0.f, 0.f}, {1.f, 1.f, nan, 0.f}};
  auto r = observe::geometricFreeSpace(bad, bev, {});
  ASSERT_TRUE(r) << r.status().message();
  EXPECT_EQ(r->at(bev.geometry.egoCell()), 1);
  // Tiny grids, one row or one column.
  for (auto [rows, cols] : {std::pair{1, 1}, std::pair{1, 7}, std::pair{9, 1}, std::pair{3, 3}}) {
    bev.geometry = core::GridGeometry::centred(0.5, rows, cols);
    auto t = observe::geometricFreeSpace(slopedStreet(0.f, 0.15f), bev, {});
    ASSERT_TRUE(t) << rows << " x " << cols << ": " << t.status().message();
    EXPECT_EQ(t->rows(), rows);
    EXPECT_EQ(t->cols(), cols);
  }
}

TEST(GeometricFreeSpace, RejectsAGroundBandThatIsNotPositive) {
  observe::GeometricFreeSpaceParams p;
  p.plane_distance_m = 0.0;
  auto r = observe::geometricFreeSpace({}, BevParams{}, p);
  ASSERT_FALSE(r);
  EXPECT_NE(r.status().message().find("plane_distance_m"), std::string::npos);
}

TEST(GeometricFreeSpace, RealKittiScanGivesAPlausibleRoadAroundTheEgo) {
  const std::filesystem::path dir =
      std::filesystem::path(ORFIELD_SHARED_DATA_DIR) / "kitti/sequences/00";
  if (!std::filesystem::exists(dir / "velodyne/000000.bin")) {
    GTEST_SKIP() << "KITTI 00 scan velodyne/000000.bin absent under " << dir.string();
  }
  auto seq = io::KittiSequence::open(dir);
  ASSERT_TRUE(seq) << seq.status().message();
  auto scan = seq->readScan(0);
  ASSERT_TRUE(scan) << scan.status().message();
  ASSERT_GT(scan->size(), 100000u);
  const BevParams bev;
  auto free = observe::geometricFreeSpace(*scan, bev, {});
  ASSERT_TRUE(free) << free.status().message();
  const double area = freeArea(*free);
  const double near5 = freeFractionNearEgo(*free, 5.0);
  const double near15 = freeFractionNearEgo(*free, 15.0);
  std::cout << "KITTI 00/000000: free " << area << " m^2, within 5 m " << near5 << ", within 15 m "
            << near15 << "\n";
  // Frame 0 of KITTI 00 is a street junction: the ego stands on the road, the road is a few
  // hundred square metres of the 64 m x 64 m window, sidewalks and buildings are not free.
  EXPECT_EQ(free->at(bev.geometry.egoCell()), 1);
  EXPECT_GE(near5, 0.7);
  EXPECT_GE(near15, 0.25);
  EXPECT_LE(near15, 0.9);
  EXPECT_GE(area, 250.0);
  EXPECT_LE(area, 2000.0);
}

}  // namespace
