// The ros1 driver in bag mode through the plugin host, on a bag written from a simulated
// sequence: the frames are the sequence's (scans and labels exactly, poses to 1e-9, the route,
// the driven future), tf and odometry give the same poses, a pose jump rejects its scan naming
// it, a missing bag fails configure naming the file; live without a master says so. The GPS +
// OSM route: NavSatFix (or a GPS CSV) + a route CSV registered onto the ground-truth route, a
// clear "not enough fixes yet", a stationary track refused with its reason, conflicting route
// sources refused naming the keys.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>

#include "bag_writer.hpp"
#include "orfield/geo/enu.hpp"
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
  p["route_topic"] = "";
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

// A drive in ENU (east 40 m, a left quarter circle of radius 20 m, north 40 m at 5 m/s), the
// map frame being ENU turned by 30 deg and moved by (100, -50): scans at 10 Hz (4 points each),
// GPS fixes at 5 Hz (stamps 0.05 s off the scans'), the driven line as the route (lat/lon).
struct GpsDrive {
  core::Pose2 map_from_enu{100.0, -50.0, 30.0 * M_PI / 180.0};
  geo::LocalEnu enu = *geo::LocalEnu::create(49.0, 8.4);
  static constexpr double kSpeed = 5.0, kT0 = 100.0;

  static core::Pose2 enuPose(double s) {  // s: metres driven
    if (s <= 40.0) return {s, 0.0, 0.0};
    const double a = std::min(s - 40.0, 10.0 * M_PI) / 20.0;
    if (s <= 40.0 + 10.0 * M_PI) return {40.0 + 20.0 * std::sin(a), 20.0 - 20.0 * std::cos(a), a};
    return {60.0, 20.0 + (s - 40.0 - 10.0 * M_PI), M_PI / 2};
  }
  double length() const { return 80.0 + 10.0 * M_PI; }
  std::vector<Eigen::Vector2d> mapRoute() const {
    std::vector<Eigen::Vector2d> r;
    for (double s = 0.0; s <= length() + 1e-9; s += 1.0)
      r.push_back((map_from_enu * enuPose(s)).translation());
    return r;
  }
  Fix fix(double t) const {
    const Eigen::Vector2d p = enuPose(kSpeed * (t - kT0)).translation();
    const Eigen::Vector3d g = enu.reverse(p.x(), p.y());
    return {t, g.x(), g.y(), 0.0};
  }
};

fs::path writeGpsBag(const GpsDrive& d, bool with_fixes) {
  const fs::path out = sequence().root / (with_fixes ? "gps_fix.bag" : "gps_nofix.bag");
  std::unique_ptr<BagWriter> w;
  EXPECT_EQ(BagWriter::open(out.string(), BagWriterOptions{}, &w), "");
  const double end = GpsDrive::kT0 + d.length() / GpsDrive::kSpeed;
  for (double t = GpsDrive::kT0; t <= end + 1e-9; t += 0.1) {
    const core::Pose2 p =
        d.map_from_enu * GpsDrive::enuPose(GpsDrive::kSpeed * (t - GpsDrive::kT0));
    EXPECT_EQ(
        w->writeScan(t, core::toPose3(p), {5, 0, 0, 1, 0, 5, 0, 1, 8, 1, 0, 1, 8, -1, 0, 1}, {}),
        "");
  }
  for (double t = GpsDrive::kT0 + 0.05; with_fixes && t <= end; t += 0.2)
    EXPECT_EQ(w->writeFix(d.fix(t)), "");
  EXPECT_EQ(w->close(), "");
  return out;
}

double distanceToPolyline(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& line) {
  double best = 1e18;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const Eigen::Vector2d d = line[i + 1] - line[i];
    const double u = std::clamp((p - line[i]).dot(d) / d.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (line[i] + u * d - p).norm());
  }
  return best;
}

YAML::Node gpsParams(const GpsDrive& d, const fs::path& bag) {
  const fs::path route = sequence().root / "osm_route.csv";
  std::ofstream out(route);
  out.precision(12);
  for (const Eigen::Vector2d& p : d.mapRoute()) {
    const Eigen::Vector2d e =
        (d.map_from_enu.inverse() * core::Pose2{p.x(), p.y(), 0}).translation();
    const Eigen::Vector3d g = d.enu.reverse(e.x(), e.y());
    out << "0," << g.x() << "," << g.y() << ",0,0\n";
  }
  YAML::Node p;
  p["bag"] = bag.string();
  p["route_topic"] = "";
  p["osm_route_file"] = route.string();
  p["registration_min_fixes"] = 20;
  p["registration_min_travel_m"] = 30.0;
  return p;
}

// Streams the drive: the scans before 20 fixes, 30 m and 60 deg of turn say so, the later ones
// carry a route on the driven line in the map frame.
void expectRegisteredRoute(plugin::Driver& d, const GpsDrive& drive) {
  core::Frame f;
  core::Status st = d.next(&f);
  EXPECT_EQ(st.code(), core::StatusCode::kFailedPrecondition);
  EXPECT_NE(st.message().find("of 20 fixes (registration_min_fixes), 0.0 of 30.0 m travelled "
                              "(registration_min_travel_m) and 0.0 of 60.0 deg turned"),
            std::string::npos)
      << st.toString();
  int waiting = 1, routed = 0;
  double worst = 0.0;
  for (int i = 0; i < 1000; ++i) {
    st = d.next(&f);
    if (st.code() == core::StatusCode::kEndOfData) break;
    if (!st.isOk()) {
      EXPECT_EQ(routed, 0) << st.toString();
      EXPECT_NE(st.message().find("no route yet"), std::string::npos) << st.toString();
      ++waiting;
      continue;
    }
    ++routed;
    ASSERT_TRUE(f.route);
    ASSERT_GE(f.route->size(), 100u);
    for (const Eigen::Vector2d& p : f.route->points)
      worst = std::max(worst, distanceToPolyline(p, drive.mapRoute()));
  }
  // 60 deg of the quarter circle: 40 + 20.9 m at 0.5 m a scan.
  EXPECT_GE(waiting, 118);
  EXPECT_LE(waiting, 125);
  EXPECT_GE(routed, 95);
  EXPECT_LT(worst, 0.3) << "registered route off the driven line";
}

TEST(Ros1GpsRoute, NavSatFixesInTheBagRegisterTheOsmRouteOntoTheDrivenLine) {
  const GpsDrive drive;
  YAML::Node p = gpsParams(drive, writeGpsBag(drive, true));
  p["navsat_topic"] = "/fix";
  Loaded l = load(p);
  ASSERT_TRUE(l.driver.hasValue()) << l.driver.status().toString();
  expectRegisteredRoute(*l.driver.value(), drive);
}

TEST(Ros1GpsRoute, AGpsCsvRegistersTheOsmRouteLikeTheFixes) {
  const GpsDrive drive;
  YAML::Node p = gpsParams(drive, writeGpsBag(drive, false));
  const fs::path csv = sequence().root / "gps_track.csv";
  std::ofstream out(csv);
  out.precision(15);
  for (double t = GpsDrive::kT0 + 0.05; t <= GpsDrive::kT0 + drive.length() / 5.0; t += 0.2) {
    const Fix f = drive.fix(t);
    out << f.stamp_s << "," << f.lat_deg << "," << f.lon_deg << ",0,0\n";
  }
  out.close();
  p["gps_file"] = csv.string();
  Loaded l = load(p);
  ASSERT_TRUE(l.driver.hasValue()) << l.driver.status().toString();
  expectRegisteredRoute(*l.driver.value(), drive);
}

TEST(Ros1GpsRoute, TooFewFixesSayHowManyItHasAndNeeds) {
  const GpsDrive drive;
  YAML::Node p = gpsParams(drive, writeGpsBag(drive, true));
  p["navsat_topic"] = "/fix";
  p["registration_min_fixes"] = 5000;
  Loaded l = load(p);
  ASSERT_TRUE(l.driver.hasValue()) << l.driver.status().toString();
  core::Frame f;
  core::Status st;
  for (int i = 0; i < 200; ++i) st = l.driver.value()->next(&f);
  EXPECT_EQ(st.code(), core::StatusCode::kFailedPrecondition);
  // Scan 199 (19.9 s): fixes at 0.05, 0.25, ... 19.85 s.
  EXPECT_NE(st.message().find("has 100 of 5000 fixes (registration_min_fixes), 99.5 of 30.0 m"),
            std::string::npos)
      << st.toString();
  EXPECT_FALSE(f.route);
}

TEST(Ros1GpsRoute, AStationaryGpsTrackIsNeverARouteAndTheErrorSaysWhy) {
  const GpsDrive drive;
  YAML::Node p = gpsParams(drive, writeGpsBag(drive, false));
  const fs::path csv = sequence().root / "gps_stationary.csv";
  std::ofstream out(csv);
  out.precision(15);
  for (double t = GpsDrive::kT0 + 0.05; t <= GpsDrive::kT0 + drive.length() / 5.0; t += 0.2) {
    const Eigen::Vector3d g = drive.enu.reverse(0.0, 0.0);  // a receiver left at the start
    out << t << "," << g.x() << "," << g.y() << ",0,0\n";
  }
  out.close();
  p["gps_file"] = csv.string();
  Loaded l = load(p);
  ASSERT_TRUE(l.driver.hasValue()) << l.driver.status().toString();
  core::Frame f;
  core::Status st;
  for (int i = 0; i < 1000; ++i) {
    st = l.driver.value()->next(&f);
    if (st.code() == core::StatusCode::kEndOfData) break;
    ASSERT_EQ(st.code(), core::StatusCode::kFailedPrecondition) << i;
    if (i == 200) {
      EXPECT_NE(st.message().find("no route yet: GPS route registration ("), std::string::npos)
          << st.toString();
      EXPECT_NE(st.message().find("the GPS track is stationary"), std::string::npos)
          << st.toString();
    }
  }
  EXPECT_EQ(st.code(), core::StatusCode::kEndOfData);
}

TEST(Ros1GpsRoute, ConflictingOrIncompleteRouteSourcesAreRefusedNamingTheKeys) {
  const GpsDrive drive;
  const YAML::Node base = gpsParams(drive, writeGpsBag(drive, true));
  struct Case {
    const char* what;
    std::vector<std::pair<const char*, const char*>> set;
    const char* expect;
  };
  const std::vector<Case> cases = {
      {"route_topic + GPS",
       {{"route_topic", "/route"}, {"navsat_topic", "/fix"}},
       "give exactly one route source, not 2: route_topic = \"/route\""},
      {"route_file + GPS",
       {{"route_file", "r.txt"}, {"navsat_topic", "/fix"}},
       "not 2: route_topic = \"\", route_file = \"r.txt\""},
      {"no GPS source", {}, "give exactly one of navsat_topic and gps_file"},
      {"both GPS sources",
       {{"navsat_topic", "/fix"}, {"gps_file", "g.csv"}},
       "give exactly one of navsat_topic and gps_file"},
      {"no OSM route",
       {{"navsat_topic", "/fix"}, {"osm_route_file", ""}},
       "osm_route_file is empty"},
      {"an OSM map",
       {{"navsat_topic", "/fix"}, {"osm_route_file", "/tmp/town.osm"}},
       "is an OSM map, which holds roads but no route"},
      {"no fixes on the topic", {{"navsat_topic", "/gps"}}, "no GPS fix on navsat_topic /gps"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    YAML::Node p = YAML::Clone(base);
    for (const auto& [k, v] : c.set) p[k] = v;
    Loaded l = load(p);
    ASSERT_FALSE(l.driver.hasValue());
    EXPECT_NE(l.driver.status().message().find(c.expect), std::string::npos)
        << l.driver.status().toString();
  }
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
