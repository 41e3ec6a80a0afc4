// Realism check: simulated HDL-64E scans of a KITTI-like street (european config) against the
// real KITTI 00 frames 0-5. Tolerances: points per scan within 20 %, ground fraction within 0.10,
// upper-block fraction within 0.10, total-variation distance <= 0.25 for the ring and range
// histograms and <= 0.35 for intensity. Skips without shared/data.
#include <gtest/gtest.h>

#include <iostream>

#include "orfield/io/kitti_sequence_reader.hpp"
#include "orfield/sim/scan_stats.hpp"
#include "orfield/sim/sim_config.hpp"

namespace {

using namespace orfield::sim;

TEST(Realism, SimulatedHdl64eScansMatchKitti00WithinTolerances) {
  const std::filesystem::path dir =
      std::filesystem::path(ORFIELD_SHARED_DATA_DIR) / "kitti/sequences/00";
  if (!std::filesystem::exists(dir / "velodyne/000000.bin")) {
    GTEST_SKIP() << "KITTI 00 scans absent under " << dir.string();
  }
  auto seq = orfield::io::KittiSequence::open(dir);
  ASSERT_TRUE(seq) << seq.status().message();
  std::vector<ScanStats> real;
  for (std::size_t i = 0; i < 6; ++i) {
    auto scan = seq->readScan(i);
    ASSERT_TRUE(scan);
    real.push_back(computeScanStats(*scan));
  }
  auto cfg = loadSimConfig(std::filesystem::path(ORFIELD_SOURCE_DIR) / "configs/sim/european.yaml");
  ASSERT_TRUE(cfg) << cfg.status().message();
  // A KITTI-like street: parked cars along both sides, buildings close, few driveways.
  cfg->town.size_m = 240;
  cfg->town.parking_probability = 1.0;
  cfg->town.parked_car_probability = 0.85;
  cfg->town.building_gap_probability = 0.05;
  cfg->town.tree_spacing_m = 12.0;
  cfg->town.roundabouts = 0;  // a straight-street scene, as KITTI 00 frames 0-5
  auto town = buildTown(cfg->town, cfg->seed);
  ASSERT_TRUE(town);
  auto route = planEgoRoute(*town, cfg->ego, cfg->seed);
  ASSERT_TRUE(route);
  auto lidar = LidarSimulator::create(*town, cfg->lidar);
  ASSERT_TRUE(lidar);
  std::vector<ScanStats> sim;
  for (std::size_t i = 30; i < route->poses.size() && sim.size() < 6; i += 40) {
    sim.push_back(computeScanStats((*lidar)->scan(sensorPose(*town, route->poses[i], 1.73), i)));
  }
  const ScanStats s = meanStats(sim), r = meanStats(real);
  std::cout << realismReport(s, r);
  EXPECT_NEAR(s.points / r.points, 1.0, 0.20);
  EXPECT_NEAR(s.ground_fraction, r.ground_fraction, 0.10);
  EXPECT_NEAR(s.upper_block_fraction, r.upper_block_fraction, 0.10);
  EXPECT_LE(totalVariation(s.ring_fraction, r.ring_fraction), 0.25);
  EXPECT_LE(totalVariation(s.range_fraction, r.range_fraction), 0.25);
  EXPECT_LE(totalVariation(s.intensity_fraction, r.intensity_fraction), 0.35);
}

}  // namespace
