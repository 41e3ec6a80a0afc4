// The ros1 driver in bag mode through the plugin host, on a bag written from a simulated
// sequence: the frames are the sequence's (scans and labels exactly, poses to 1e-9, the route,
// the driven future), tf and odometry give the same poses, a pose jump rejects its scan naming
// it, a missing bag fails configure naming the file; live without a master says so.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>

#include "bag_writer.hpp"
#include "orfield/io/kitti_sequence.hpp"
#include "orfield/io/kitti_sequence_reader.hpp"
#include "orfield/log/logging.hpp"
#include "orfield/plugin/frame_access.hpp"
#include "orfield/plugin/plugin_host.hpp"
#include "orfield/sim/recorder.hpp"

namespace orfield::ros1 {
namespace {

namespace fs = std::filesystem;

struct Loaded {
  std::unique_ptr<plugin::PluginHost> host;
  core::Expected<std::shared_ptr<plugin::Driver>> driver{core::internalError("not loaded")};
};

Loaded load(const YAML::Node& params) {
  Loaded l;
  l.host = std::make_unique<plugin::PluginHost>(log::makeLogger("test", spdlog::level::warn));
  l.host->setSearchPaths({ROS1_PLUGIN_DIR});
  EXPECT_TRUE(l.host->scan().isOk());
  auto info = l.host->find("ros1");
  EXPECT_TRUE(info.hasValue());
  if (!info) return l;
  YAML::Node merged = info.value()->schema->defaults();
  for (const auto& kv : params) merged[kv.first.as<std::string>()] = kv.second;
  plugin::PluginContext ctx;
  ctx.params = merged;
  l.driver = l.host->createDriver("ros1", ctx);
  return l;
}

// A 6-frame simulated sequence, shared by the tests of this process.
struct Sequence {
  fs::path root;
  std::unique_ptr<io::KittiSequence> seq;
  Sequence() {
    root = fs::path(::testing::TempDir()) / ("orfield_ros1_test_" + std::to_string(getpid()));
    fs::remove_all(root);
    sim::SimConfig cfg;
    cfg.town.size_m = 160.0;
    cfg.town.block_m = 60.0;
    cfg.frames = 6;
    cfg.seed = 3;
    auto rec = sim::recordSequence(cfg, root);
    EXPECT_TRUE(rec.hasValue()) << rec.status().toString();
    auto s = io::KittiSequence::open(root / "sequences" / "00");
    EXPECT_TRUE(s.hasValue()) << s.status().toString();
    if (s) seq = std::make_unique<io::KittiSequence>(std::move(*s));
  }
  ~Sequence() {
    std::error_code ec;
    fs::remove_all(root, ec);
  }
};

const Sequence& sequence() {
  static const Sequence s;
  return s;
}

// Writes the sequence as a bag; `jump_at` >= 0 moves that frame's pose 20 m sideways.
fs::path writeBag(const std::string& name, const BagWriterOptions& options, int jump_at = -1) {
  const Sequence& s = sequence();
  const fs::path out = s.root / name;
  std::unique_ptr<BagWriter> w;
  EXPECT_EQ(BagWriter::open(out.string(), options, &w), "");
  Route route;
  route.points = s.seq->route()->points;
  EXPECT_EQ(w->writeRoute(1.0, route), "");
  for (std::size_t i = 0; i < s.seq->scanCount(); ++i) {
    auto cloud = s.seq->readScan(i);
    EXPECT_TRUE(cloud.hasValue());
    std::vector<float> xyzi;
    for (const auto& p : cloud->points) xyzi.insert(xyzi.end(), {p.x, p.y, p.z, p.intensity});
    core::Pose3 pose = s.seq->poses()[i];
    if (static_cast<int>(i) == jump_at) pose.translation().y() += 20.0;
    EXPECT_EQ(w->writeScan(1.0 + s.seq->times()[i], pose, xyzi, cloud->labels), "");
  }
  EXPECT_EQ(w->close(), "");
  return out;
}

std::vector<core::Frame> streamAll(plugin::Driver& d, core::Status* last) {
  std::vector<core::Frame> frames;
  for (int i = 0; i < 50; ++i) {
    core::Frame f;
    *last = d.next(&f);
    if (!last->isOk()) break;
    frames.push_back(std::move(f));
  }
  return frames;
}

void expectSequenceFrames(const std::vector<core::Frame>& frames) {
  const io::KittiSequence& seq = *sequence().seq;
  ASSERT_EQ(frames.size(), seq.scanCount());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    SCOPED_TRACE("frame " + std::to_string(i));
    const core::Frame& f = frames[i];
    EXPECT_EQ(f.index, static_cast<std::int64_t>(i));
    EXPECT_NEAR(f.stamp_s, 1.0 + seq.times()[i], 1e-6);
    EXPECT_TRUE(f.pose.isApprox(seq.poses()[i], 1e-9));
    auto cloud = seq.readScan(i);
    ASSERT_TRUE(cloud.hasValue());
    ASSERT_EQ(f.cloud.size(), cloud->size());
    for (std::size_t k = 0; k < cloud->size(); k += 97) {
      EXPECT_EQ(f.cloud.points[k].x, cloud->points[k].x);
      EXPECT_EQ(f.cloud.points[k].intensity, cloud->points[k].intensity);
    }
    EXPECT_EQ(f.cloud.labels, cloud->labels);
    ASSERT_TRUE(f.route);
    EXPECT_EQ(f.route->points, seq.route()->points);
    ASSERT_TRUE(f.ground_truth);
    EXPECT_LT(f.ground_truth->future_ego.points.front().norm(), 1e-9);
    if (i + 1 < frames.size()) {
      EXPECT_GE(f.ground_truth->future_ego.points.size(), 2u);
    }
  }
}

TEST(Ros1BagMode, StreamsTheConvertedSequenceScansPosesRouteAndFuture) {
  const fs::path bag = writeBag("tf.bag", BagWriterOptions{});
  YAML::Node p;
  p["bag"] = bag.string();
  Loaded l = load(p);
  ASSERT_TRUE(l.driver.hasValue()) << l.driver.status().toString();
  core::Status last;
  const auto frames = streamAll(*l.driver.value(), &last);
  EXPECT_EQ(last.code(), core::StatusCode::kEndOfData) << last.toString();
  expectSequenceFrames(frames);
  EXPECT_EQ(l.driver.value()->frameCount(), static_cast<std::int64_t>(frames.size()));
}

TEST(Ros1BagMode, OdometryAndALidarAboveBaseLinkGiveTheSamePoses) {
  BagWriterOptions o;
  o.odometry_topic = "/odom";
  o.base_to_lidar.translation() << 0.3, 0.0, 1.73;
  const fs::path bag = writeBag("odom.bag", o);
  for (const char* topic : {"", "/odom"}) {
    SCOPED_TRACE(std::string("odometry_topic = ") + topic);
    YAML::Node p;
    p["bag"] = bag.string();
    p["odometry_topic"] = topic;
    Loaded l = load(p);
    ASSERT_TRUE(l.driver.hasValue()) << l.driver.status().toString();
    core::Status last;
    expectSequenceFrames(streamAll(*l.driver.value(), &last));
  }
}

TEST(Ros1BagMode, SeekReadsTheFrameASequentialReadGives) {
  const fs::path bag = writeBag("seek.bag", BagWriterOptions{});
  YAML::Node p;
  p["bag"] = bag.string();
  Loaded l = load(p);
  ASSERT_TRUE(l.driver.hasValue()) << l.driver.status().toString();
  plugin::Driver& d = *l.driver.value();
  ASSERT_TRUE(d.seek(3).isOk());
  core::Frame f;
  ASSERT_TRUE(d.next(&f).isOk());
  EXPECT_EQ(f.index, 3);
  EXPECT_TRUE(f.pose.isApprox(sequence().seq->poses()[3], 1e-9));
  core::Frame pose_only;
  plugin::requestPoseOnly(&pose_only);
  ASSERT_TRUE(d.seek(2).isOk());
  ASSERT_TRUE(d.next(&pose_only).isOk());
  EXPECT_EQ(pose_only.index, 2);
  EXPECT_TRUE(pose_only.cloud.empty());
  EXPECT_FALSE(pose_only.ground_truth.has_value());
  EXPECT_TRUE(pose_only.pose.isApprox(sequence().seq->poses()[2], 1e-9));
  ASSERT_TRUE(d.next(&f).isOk());  // the whole frame after a pose-only one
  EXPECT_EQ(f.index, 3);
  EXPECT_EQ(f.cloud.size(), sequence().seq->readScan(3)->size());
  ASSERT_TRUE(d.seek(99).isOk());
  EXPECT_EQ(d.next(&f).code(), core::StatusCode::kEndOfData);
  EXPECT_EQ(d.seek(-1).code(), core::StatusCode::kInvalidArgument);
}

TEST(Ros1BagMode, APoseJumpRejectsItsScanNamingTheJumpAndThenGoesOn) {
  const fs::path bag = writeBag("jump.bag", BagWriterOptions{}, 3);
  YAML::Node p;
  p["bag"] = bag.string();
  Loaded l = load(p);
  ASSERT_TRUE(l.driver.hasValue()) << l.driver.status().toString();
  plugin::Driver& d = *l.driver.value();
  core::Frame f;
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(d.next(&f).isOk()) << i;
  const core::Status jump = d.next(&f);
  EXPECT_EQ(jump.code(), core::StatusCode::kFailedPrecondition);
  EXPECT_NE(jump.message().find("pose jumped"), std::string::npos) << jump.toString();
  EXPECT_NE(jump.message().find("pose_jump_m = 5"), std::string::npos) << jump.toString();
  // Back on the track: a jump again (20 m back), then normal frames.
  EXPECT_EQ(d.next(&f).code(), core::StatusCode::kFailedPrecondition);
  EXPECT_TRUE(d.next(&f).isOk());
}

TEST(Ros1BagMode, ARouteFileReplacesTheBagsRoute) {
  const fs::path bag = writeBag("route.bag", BagWriterOptions{});
  core::Path route;
  route.points = {{0.0, 0.0}, {5.0, 1.0}, {10.0, 3.0}};
  const fs::path file = sequence().root / "route_guidance.txt";
  std::ofstream(file) << io::formatGuidance(route);
  YAML::Node p;
  p["bag"] = bag.string();
  p["route_file"] = file.string();
  Loaded l = load(p);
  ASSERT_TRUE(l.driver.hasValue()) << l.driver.status().toString();
  core::Frame f;
  ASSERT_TRUE(l.driver.value()->next(&f).isOk());
  ASSERT_TRUE(f.route);
  ASSERT_EQ(f.route->points.size(), 3u);
  EXPECT_NEAR(f.route->points[2].y(), 3.0, 1e-9);
  p["route_file"] = (sequence().root / "missing_route.txt").string();
  Loaded bad = load(p);
  ASSERT_FALSE(bad.driver.hasValue());
  EXPECT_NE(bad.driver.status().message().find("missing_route.txt"), std::string::npos)
      << bad.driver.status().toString();
}

TEST(Ros1BagMode, AMissingBagFailsConfigureNamingTheFile) {
  YAML::Node p;
  p["bag"] = "/nonexistent/drive.bag";
  Loaded l = load(p);
  ASSERT_FALSE(l.driver.hasValue());
  EXPECT_NE(l.driver.status().message().find("/nonexistent/drive.bag"), std::string::npos)
      << l.driver.status().toString();
}

TEST(Ros1BagMode, AWrongPointsTopicFailsConfigureNamingIt) {
  const fs::path bag = writeBag("topic.bag", BagWriterOptions{});
  YAML::Node p;
  p["bag"] = bag.string();
  p["points_topic"] = "/velodyne_points";
  Loaded l = load(p);
  ASSERT_FALSE(l.driver.hasValue());
  EXPECT_NE(l.driver.status().message().find("no message on /velodyne_points"), std::string::npos)
      << l.driver.status().toString();
}

TEST(Ros1Live, WithoutAMasterNextSaysHowToGetOne) {
  ::unsetenv("ROS_MASTER_URI");
  Loaded l = load(YAML::Node(YAML::NodeType::Map));
  ASSERT_TRUE(l.driver.hasValue()) << l.driver.status().toString();
  core::Frame f;
  const core::Status st = l.driver.value()->next(&f);
  EXPECT_EQ(st.code(), core::StatusCode::kFailedPrecondition);
  EXPECT_NE(st.message().find("ROS_MASTER_URI"), std::string::npos) << st.toString();
  EXPECT_EQ(l.driver.value()->frameCount(), -1);
}

}  // namespace
}  // namespace orfield::ros1
