// Recorder: a short simulated sequence is read back by the KITTI readers exactly as real data
// (poses through calib Tr, scans with labels, guidance in the LiDAR frame of scan 0), and the
// config loader names the file and key of a bad value.
#include <gtest/gtest.h>

#include <random>

#include "orfield/io/kitti_sequence_reader.hpp"
#include "orfield/sim/recorder.hpp"

namespace {

using namespace orfield::sim;

TEST(Recorder, WritesALayoutTheReadersAccept) {
  SimConfig cfg;
  cfg.town.size_m = 160;
  cfg.town.block_m = 55;
  cfg.frames = 4;
  cfg.seed = 3;
  cfg.sequence = "07";
  std::random_device rd;
  const auto out = std::filesystem::temp_directory_path() / ("orfield_rec_" + std::to_string(rd()));
  int calls = 0;
  auto summary = recordSequence(cfg, out, [&](int done, int total) {
    ++calls;
    EXPECT_LE(done, total);
  });
  ASSERT_TRUE(summary) << summary.status().message();
  EXPECT_EQ(summary->frames, 4);
  EXPECT_EQ(calls, 4);
  auto seq = orfield::io::KittiSequence::open(out / "sequences" / "07");
  ASSERT_TRUE(seq) << seq.status().message();
  EXPECT_EQ(seq->size(), 4u);
  EXPECT_TRUE(seq->hasScans());
  EXPECT_TRUE(seq->hasLabels());
  EXPECT_TRUE(seq->poses()[0].isApprox(orfield::core::Pose3::Identity(), 1e-6));
  // The car moves forward (+x of scan 0) by a few decimetres per frame.
  EXPECT_GT(seq->poses()[3].translation().x(), 0.3);
  EXPECT_LT(std::abs(seq->poses()[3].translation().y()), 1.0);
  auto scan = seq->readScan(1);
  ASSERT_TRUE(scan) << scan.status().message();
  EXPECT_GT(scan->size(), 50000u);
  ASSERT_TRUE(seq->route().has_value());
  EXPECT_GT(seq->route()->lengthM(), 50.0);
  // The noise-free guidance starts near the car (a few metres: lane offset), the noisy one
  // further (global offset up to 6 m plus jitter).
  auto truth = orfield::io::readGuidance(out / "sequences" / "07" / "guidance_osm_truth.txt");
  ASSERT_TRUE(truth);
  double best = 1e9;
  for (const auto& p : truth->points) best = std::min(best, p.norm());
  EXPECT_LT(best, 6.0);
  for (const char* f : {"map.osm", "map_truth.osm", "town.png", "times.txt", "poses_truth.txt"}) {
    EXPECT_TRUE(std::filesystem::exists(out / "sequences" / "07" / f)) << f;
  }
  // No temporary files are left behind.
  for (const auto& e : std::filesystem::recursive_directory_iterator(out)) {
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
  }
  std::filesystem::remove_all(out);
}

TEST(SimConfig, RejectsBadValuesNamingFileAndKey) {
  auto a = simConfigFromYaml(YAML::Load("{town: {lanes_max: -2}}"), "configs/sim/x.yaml");
  ASSERT_FALSE(a);
  EXPECT_NE(a.status().message().find("configs/sim/x.yaml"), std::string::npos);
  EXPECT_NE(a.status().message().find("town.lanes_max = -2"), std::string::npos)
      << a.status().message();
  auto b = simConfigFromYaml(YAML::Load("{anchor: {lat_deg: 123, lon_deg: 8}}"), "y.yaml");
  ASSERT_FALSE(b);
  EXPECT_NE(b.status().message().find("latitude 123"), std::string::npos) << b.status().message();
  auto c = simConfigFromYaml(YAML::Load("{lidars: {}}"), "z.yaml");
  ASSERT_FALSE(c);
  EXPECT_NE(c.status().message().find("unknown key 'lidars'"), std::string::npos);
}

// Found by fuzz/fuzz_sim_config (fuzz/corpus/sim_config/crash_key_not_a_scalar): keys and
// values of the wrong YAML shape are errors naming the file, not an uncaught yaml-cpp exception.
TEST(SimConfig, AKeyOrValueOfTheWrongYamlShapeIsAnErrorNamingTheFile) {
  for (const char* text : {"? [a, b]\n: 1\n", "sequence: {a: 1}\n", "town: {? [x]: 1}\n"}) {
    auto r = simConfigFromYaml(YAML::Load(text), "w.yaml");
    ASSERT_FALSE(r.hasValue()) << text;
    EXPECT_NE(r.status().message().find("w.yaml"), std::string::npos) << r.status().message();
  }
}

TEST(SimConfig, ShippedConfigsLoad) {
  for (const char* name : {"european.yaml", "suburban.yaml", "suburban_kitti.yaml"}) {
    auto cfg = loadSimConfig(std::filesystem::path(ORFIELD_SOURCE_DIR) / "configs/sim" / name);
    EXPECT_TRUE(cfg) << name << ": " << cfg.status().message();
  }
}

}  // namespace
