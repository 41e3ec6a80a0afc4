// The replay driver through the plugin host: a written sequence streams its frames and future,
// a route-only sequence streams empty clouds, and a missing folder fails configure().
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

#include <spdlog/sinks/ostream_sink.h>

#include "orfield/io/kitti_scan.hpp"
#include "orfield/io/kitti_sequence.hpp"
#include "orfield/log/logging.hpp"
#include "orfield/plugin/plugin_host.hpp"

namespace {

using orfield::core::Pose3;

struct Loaded {
  std::unique_ptr<orfield::plugin::PluginHost> host;
  orfield::core::Expected<std::shared_ptr<orfield::plugin::Driver>> driver{
      orfield::core::internalError("not loaded")};
};

Loaded load(const YAML::Node& params, std::shared_ptr<spdlog::logger> logger = nullptr) {
  Loaded l;
  l.host = std::make_unique<orfield::plugin::PluginHost>(
      orfield::log::makeLogger("test", spdlog::level::warn));
  l.host->setSearchPaths({REPLAY_PLUGIN_DIR});
  EXPECT_TRUE(l.host->scan().isOk());
  auto info = l.host->find("replay");
  EXPECT_TRUE(info.hasValue());
  if (!info) return l;
  YAML::Node merged = info.value()->schema->defaults();
  for (const auto& kv : params) merged[kv.first.as<std::string>()] = kv.second;
  orfield::plugin::PluginContext ctx;
  ctx.params = merged;
  ctx.logger = std::move(logger);
  l.driver = l.host->createDriver("replay", ctx);
  return l;
}

std::filesystem::path writeSequence(int frames, bool scans) {
  std::random_device rd;
  const auto root =
      std::filesystem::temp_directory_path() / ("orfield_replay_" + std::to_string(rd()));
  const auto dir = root / "sequences" / "05";
  std::filesystem::create_directories(dir / "velodyne");
  const auto calib = orfield::io::kittiOdometryCalib();
  std::vector<Pose3> lidar;
  for (int i = 0; i < frames; ++i) {
    Pose3 p = Pose3::Identity();
    p.translation() << 1.0 * i, 0.0, 0.0;  // 1 m per frame along x
    lidar.push_back(p);
  }
  std::ofstream(dir / "calib.txt") << orfield::io::formatCalib(calib);
  std::ofstream(dir / "poses.txt")
      << orfield::io::formatPoses(orfield::io::lidarToCameraPoses(lidar, calib.tr));
  orfield::core::Path route;
  route.points = {{-5.0, 0.0}, {100.0, 0.0}};
  std::ofstream(dir / "guidance_osm.txt") << orfield::io::formatGuidance(route);
  if (scans) {
    orfield::core::PointCloud c;
    c.points = {{5.f, 0.f, -1.7f, 0.2f}};
    for (int i = 0; i < frames; ++i) {
      char name[32];
      std::snprintf(name, sizeof(name), "%06d.bin", i);
      std::ofstream(dir / "velodyne" / name, std::ios::binary) << orfield::io::encodeVelodyneBin(c);
    }
  }
  return root;
}

TEST(ReplayDriver, StreamsFramesWithPosesScansAndTheDrivenFuture) {
  const auto root = writeSequence(12, true);
  YAML::Node p;
  p["root"] = root.string();
  p["sequence"] = "05";
  p["future_length_m"] = 5.0;
  p["full_observation_frames"] = 2;
  p["full_observation_step"] = 1;
  auto l = load(p);
  ASSERT_TRUE(l.driver) << l.driver.status().message();
  auto& d = *l.driver.value();
  EXPECT_EQ(d.frameCount(), 12);
  orfield::core::Frame f;
  ASSERT_TRUE(d.next(&f).isOk());
  ASSERT_TRUE(d.next(&f).isOk());
  EXPECT_EQ(f.index, 1);
  EXPECT_NEAR(f.pose.translation().x(), 1.0, 1e-6);
  EXPECT_NEAR(f.stamp_s, 0.1, 1e-9);
  EXPECT_EQ(f.cloud.size(), 1u);
  ASSERT_TRUE(f.route);
  ASSERT_TRUE(f.ground_truth.has_value());
  // 5 m of future at 1 m per frame, in the ego frame: straight ahead.
  EXPECT_EQ(f.ground_truth->future_ego.size(), 6u);
  EXPECT_NEAR(f.ground_truth->future_ego.points.back().x(), 5.0, 1e-6);
  // Frames 0..3 aggregated into frame 1: the point 5 m ahead of frame k lies at 5 + k - 1.
  ASSERT_EQ(f.ground_truth->full_observation.size(), 4u);
  EXPECT_NEAR(f.ground_truth->full_observation.points[0].x, 4.0, 1e-4);
  int n = 2;
  while (d.next(&f).isOk()) ++n;
  EXPECT_EQ(n, 12);
  EXPECT_EQ(d.next(&f).code(), orfield::core::StatusCode::kEndOfData);
  std::filesystem::remove_all(root);
}

// Non-finite points the reader removes are counted in the log, per frame and in total (issue 16
// item 9: they went silently).
TEST(ReplayDriver, DroppedNonFinitePointsAreCountedInTheLog) {
  const auto root = writeSequence(3, true);
  orfield::core::PointCloud bad;
  bad.points = {{5.f, 0.f, -1.7f, 0.2f}, {NAN, 0.f, 0.f, 0.f}, {0.f, INFINITY, 0.f, 0.f}};
  std::ofstream(root / "sequences/05/velodyne/000001.bin", std::ios::binary)
      << orfield::io::encodeVelodyneBin(bad);
  std::ostringstream log;
  auto logger = std::make_shared<spdlog::logger>(
      "replay", std::make_shared<spdlog::sinks::ostream_sink_mt>(log));
  YAML::Node p;
  p["root"] = root.string();
  p["sequence"] = "05";
  auto l = load(p, logger);
  ASSERT_TRUE(l.driver) << l.driver.status().message();
  orfield::core::Frame f;
  ASSERT_TRUE(l.driver.value()->next(&f).isOk());
  EXPECT_EQ(log.str(), "") << "frame 0 is clean";
  ASSERT_TRUE(l.driver.value()->next(&f).isOk());
  EXPECT_EQ(f.cloud.size(), 1u);
  logger->flush();
  EXPECT_NE(log.str().find("replay frame 1: dropped 2 of 3 points with a NaN or inf value"),
            std::string::npos)
      << log.str();
  std::filesystem::remove_all(root);
}

// Issue 16 item 4: an unreadable scan returned the error without advancing, so the runner read
// the same frame ten times and stopped. The error names the frame and the next call delivers the
// next frame; the same for a scan of the full observation.
TEST(ReplayDriver, AnUnreadableScanFailsItsFrameNamingItAndTheNextCallDeliversTheNextFrame) {
  const auto root = writeSequence(5, true);
  std::ofstream(root / "sequences/05/velodyne/000001.bin", std::ios::binary) << "fifteen bytes..";
  YAML::Node p;
  p["root"] = root.string();
  p["sequence"] = "05";
  auto l = load(p);
  ASSERT_TRUE(l.driver) << l.driver.status().message();
  auto& d = *l.driver.value();
  orfield::core::Frame f;
  ASSERT_TRUE(d.next(&f).isOk());
  EXPECT_EQ(f.index, 0);
  const orfield::core::Status bad = d.next(&f);
  ASSERT_FALSE(bad.isOk());
  EXPECT_EQ(f.index, 1) << "the failed frame is named";
  EXPECT_EQ(f.sequence, "05");
  EXPECT_NE(bad.message().find("replay frame 1"), std::string::npos) << bad.message();
  EXPECT_NE(bad.message().find("000001.bin"), std::string::npos) << bad.message();
  ASSERT_TRUE(d.next(&f).isOk());
  EXPECT_EQ(f.index, 2);

  // The full observation of frames 0 and 2 reads scan 1: they fail as well, frames 3 and 4 not.
  p["full_observation_frames"] = 1;
  p["full_observation_step"] = 1;
  auto full = load(p);
  ASSERT_TRUE(full.driver) << full.driver.status().message();
  auto& g = *full.driver.value();
  std::vector<std::int64_t> ok;
  for (int call = 0; call < 5; ++call) {
    orfield::core::Frame h;
    const orfield::core::Status st = g.next(&h);
    EXPECT_EQ(h.index, call) << "every call names its frame";
    if (st.isOk()) ok.push_back(h.index);
    if (!st.isOk() && call != 1) {
      EXPECT_NE(st.message().find("replay frame " + std::to_string(call) +
                                  ": replay full "
                                  "observation"),
                std::string::npos)
          << st.message();
    }
  }
  EXPECT_EQ(ok, std::vector<std::int64_t>({3, 4}));
  orfield::core::Frame end;
  EXPECT_EQ(g.next(&end).code(), orfield::core::StatusCode::kEndOfData);
  std::filesystem::remove_all(root);
}

TEST(ReplayDriver, StreamsARouteOnlySequenceWithEmptyClouds) {
  const auto root = writeSequence(4, false);
  YAML::Node p;
  p["root"] = root.string();
  p["sequence"] = "05";
  auto l = load(p);
  ASSERT_TRUE(l.driver) << l.driver.status().message();
  orfield::core::Frame f;
  ASSERT_TRUE(l.driver.value()->next(&f).isOk());
  EXPECT_TRUE(f.cloud.empty());
  ASSERT_TRUE(f.route);
  EXPECT_EQ(f.route->size(), 2u);
  std::filesystem::remove_all(root);
}

TEST(ReplayDriver, FailsConfigureOnAMissingSequenceNamingTheFolder) {
  YAML::Node p;
  p["root"] = "/nonexistent_root";
  p["sequence"] = "42";
  auto l = load(p);
  ASSERT_FALSE(l.driver);
  EXPECT_NE(l.driver.status().message().find("/nonexistent_root/sequences/42"), std::string::npos)
      << l.driver.status().message();
}

TEST(ReplayDriver, StreamsRealKitti08FromPosesAndRouteAlone) {
  const std::filesystem::path data = ORFIELD_SHARED_DATA_DIR;
  if (!std::filesystem::exists(data / "kitti/sequences/08/poses.txt")) {
    GTEST_SKIP() << "KITTI 08 absent under " << data.string();
  }
  YAML::Node p;
  p["root"] = (data / "kitti").string();
  p["sequence"] = "08";
  p["max_frames"] = 3;
  auto l = load(p);
  ASSERT_TRUE(l.driver) << l.driver.status().message();
  orfield::core::Frame f;
  ASSERT_TRUE(l.driver.value()->next(&f).isOk());
  EXPECT_TRUE(f.cloud.empty());
  ASSERT_TRUE(f.route);
  EXPECT_GT(f.route->size(), 6000u);
  ASSERT_TRUE(f.ground_truth.has_value());
  EXPECT_NEAR(f.ground_truth->future_ego.lengthM(), 60.0, 2.0);
}

}  // namespace
