// Route registration: a synthetic track with a known transform and clock offset, bad inputs, and
// KITTI 08 (kitti_08.csv + kitti_08_hmi.csv against poses.txt) with median residual < 1.5 m.
#include <gtest/gtest.h>

#include <chrono>
#include <random>

#include "orfield/geo/enu.hpp"
#include "orfield/geo/route_registration.hpp"
#include "orfield/io/kitti_sequence_reader.hpp"

namespace {

using orfield::core::Pose2;
using orfield::core::Pose3;

TEST(RouteRegistration, RecoversAKnownTransformAndClockOffset) {
  // Poses: an L-shaped drive at 10 m/s, 10 Hz, 60 s.
  std::vector<Pose3> poses;
  std::vector<double> times;
  for (int i = 0; i < 600; ++i) {
    const double t = 0.1 * i;
    Eigen::Vector2d p = t < 30 ? Eigen::Vector2d(10 * t, 0) : Eigen::Vector2d(300, 10 * (t - 30));
    p.y() += 5.0 * std::sin(0.2 * t);
    Pose3 pose = Pose3::Identity();
    pose.translation() << p.x(), p.y(), 0.0;
    poses.push_back(pose);
    times.push_back(t);
  }
  // The true ENU -> poses transform, and the track starting 7.3 s before the sequence.
  const Pose2 truth{40.0, -25.0, 0.6};
  const Pose2 inv = truth.inverse();
  auto enu = orfield::geo::LocalEnu::create(48.98, 8.39);
  ASSERT_TRUE(enu);
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.3);
  std::vector<orfield::io::GpsSample> track;
  const double t0 = 1.3e9;
  for (double tg = 0.0; tg < 75.0; tg += 0.31) {
    const double ts = tg - 7.3;  // sequence time
    Eigen::Vector2d p;
    const double tc = std::clamp(ts, 0.0, 59.9);
    p = tc < 30 ? Eigen::Vector2d(10 * tc, 0) : Eigen::Vector2d(300, 10 * (tc - 30));
    p.y() += 5.0 * std::sin(0.2 * tc);
    const Eigen::Vector2d e = inv.transform(p) + Eigen::Vector2d(noise(rng), noise(rng));
    const Eigen::Vector3d lla = enu->reverse(e.x(), e.y());
    track.push_back({t0 + tg, lla.x(), lla.y(), 0.0});
  }
  std::vector<orfield::io::GpsSample> route = {track.front(), track[track.size() / 2],
                                               track.back()};
  auto r = orfield::geo::registerRoute(track, route, poses, times);
  ASSERT_TRUE(r) << r.status().message();
  EXPECT_NEAR(r->time_offset_s, 7.3, 0.1);
  EXPECT_LT(r->median_residual_m, 0.5);
  // The transform is relative to the ENU anchored at the track's first sample.
  auto enu0 = orfield::geo::LocalEnu::create(track.front().lat_deg, track.front().lon_deg);
  const Eigen::Vector2d q = enu0->toXY(track[100].lat_deg, track[100].lon_deg);
  const Eigen::Vector2d expect = truth.transform(enu->toXY(track[100].lat_deg, track[100].lon_deg));
  EXPECT_LT((r->enu_to_poses.transform(q) - expect).norm(), 0.5);
  // Output resampled at 0.5 m.
  ASSERT_GT(r->route.size(), 10u);
  EXPECT_NEAR((r->route.points[2] - r->route.points[1]).norm(), 0.5, 1e-6);
}

TEST(RouteRegistration, RejectsARouteFileGivenAsTheTrack) {
  std::vector<orfield::io::GpsSample> zeros(20, {0.0, 48.98, 8.39, 0.0});
  std::vector<Pose3> poses(20, Pose3::Identity());
  std::vector<double> times(20, 0.0);
  for (int i = 0; i < 20; ++i) times[i] = 0.1 * i;
  auto r = orfield::geo::registerRoute(zeros, zeros, poses, times);
  ASSERT_FALSE(r);
  EXPECT_NE(r.status().message().find("does not increase"), std::string::npos);
}

// One GPS timestamp years away (1e9 s, or 1e17 s where 1 s steps no longer move the offset)
// made the coarse clock search run for ever (issue 16 item 6): now an error at once, naming the
// gap and the sample.
TEST(RouteRegistration, AFarOffTimestampIsRefusedAtOnceNamingTheSample) {
  std::vector<Pose3> poses(200, Pose3::Identity());
  std::vector<double> times(200);
  for (int i = 0; i < 200; ++i) {
    times[i] = 0.1 * i;
    poses[i].translation() << 10.0 * times[i], 0.0, 0.0;
  }
  auto enu = orfield::geo::LocalEnu::create(48.98, 8.39);
  ASSERT_TRUE(enu);
  for (const double far : {1e9, 1e17}) {
    std::vector<orfield::io::GpsSample> track;
    for (int k = 0; k < 30; ++k) {
      const Eigen::Vector3d lla = enu->reverse(10.0 * k, 0.0);
      track.push_back({1.3e9 + k, lla.x(), lla.y(), 0.0});
    }
    track.back().time_s = 1.3e9 + far;
    const auto t0 = std::chrono::steady_clock::now();
    auto r = orfield::geo::registerRoute(track, track, poses, times);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_LT(s, 1.0) << far;
    ASSERT_FALSE(r) << far;
    EXPECT_EQ(r.status().code(), orfield::core::StatusCode::kInvalidArgument);
    EXPECT_NE(r.status().message().find("before GPS sample 29"), std::string::npos)
        << r.status().message();
    EXPECT_NE(r.status().message().find("limit 100000"), std::string::npos) << r.status().message();
  }
}

// Poses driving 200 m along x at 10 m/s for the sanity tests below.
void straightDrive(std::vector<Pose3>* poses, std::vector<double>* times) {
  for (int i = 0; i < 200; ++i) {
    times->push_back(0.1 * i);
    Pose3 p = Pose3::Identity();
    p.translation() << 10.0 * times->back(), 0.0, 0.0;
    poses->push_back(p);
  }
}

// Issue 16 item 8: a stationary GPS track was registered (with a 231 m residual) and written.
TEST(RouteRegistration, AStationaryTrackIsRefusedNamingItsExtent) {
  std::vector<Pose3> poses;
  std::vector<double> times;
  straightDrive(&poses, &times);
  auto enu = orfield::geo::LocalEnu::create(48.98, 8.39);
  ASSERT_TRUE(enu);
  std::vector<orfield::io::GpsSample> track;
  for (int k = 0; k < 40; ++k) {
    const Eigen::Vector3d lla = enu->reverse(0.1 * (k % 3), 0.05 * (k % 2));  // GPS jitter only
    track.push_back({1.3e9 + k, lla.x(), lla.y(), 0.0});
  }
  auto r = orfield::geo::registerRoute(track, track, poses, times);
  ASSERT_FALSE(r);
  const std::string& m = r.status().message();
  EXPECT_NE(m.find("the GPS track is stationary: its 40 samples stay within 0.21 m"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("the poses move 199.0 m"), std::string::npos) << m;
}

// A moving track of another drive (a 30 m circle against the straight poses) fits badly:
// refused naming the residual and the threshold instead of writing a route.
TEST(RouteRegistration, AResidualAboveTheThresholdIsRefusedNamingIt) {
  std::vector<Pose3> poses;
  std::vector<double> times;
  straightDrive(&poses, &times);
  auto enu = orfield::geo::LocalEnu::create(48.98, 8.39);
  ASSERT_TRUE(enu);
  std::vector<orfield::io::GpsSample> track;
  for (int k = 0; k < 40; ++k) {
    const double a = 2.0 * M_PI * k / 40.0;
    const Eigen::Vector3d lla = enu->reverse(30.0 * std::cos(a), 30.0 * std::sin(a));
    track.push_back({1.3e9 + k, lla.x(), lla.y(), 0.0});
  }
  auto r = orfield::geo::registerRoute(track, track, poses, times);
  ASSERT_FALSE(r);
  const std::string& m = r.status().message();
  EXPECT_NE(m.find("registration failed: the median cross-track residual is"), std::string::npos)
      << m;
  EXPECT_NE(m.find("more than 10 m"), std::string::npos) << m;
}

// One far-off vertex in the route CSV was resampled at 0.5 m into a 725 MB guidance file: now
// an error naming the point and its distance.
TEST(RouteRegistration, AFarRouteVertexIsRefusedNamingIt) {
  std::vector<Pose3> poses;
  std::vector<double> times;
  straightDrive(&poses, &times);
  auto enu = orfield::geo::LocalEnu::create(48.98, 8.39);
  ASSERT_TRUE(enu);
  std::vector<orfield::io::GpsSample> track;
  for (int k = 0; k < 40; ++k) {
    const Eigen::Vector3d lla = enu->reverse(5.0 * k, 0.0);
    track.push_back({1.3e9 + k, lla.x(), lla.y(), 0.0});
  }
  ASSERT_TRUE(orfield::geo::registerRoute(track, track, poses, times));
  std::vector<orfield::io::GpsSample> route(track.begin(), track.begin() + 10);
  const Eigen::Vector3d far = enu->reverse(45.0, 300000.0);  // 300 km north
  route[6] = {0.0, far.x(), far.y(), 0.0};
  auto r = orfield::geo::registerRoute(track, route, poses, times);
  ASSERT_FALSE(r);
  const std::string& m = r.status().message();
  EXPECT_NE(m.find("route point 6 (lat "), std::string::npos) << m;
  EXPECT_NE(m.find("m from the previous one, more than 1000 m"), std::string::npos) << m;
}

TEST(RouteRegistrationRealData, Kitti08TrackRegistersWithMedianResidualUnder1_5m) {
  const std::filesystem::path data = ORFIELD_SHARED_DATA_DIR;
  const auto seq_dir = data / "kitti/sequences/08";
  if (!std::filesystem::exists(seq_dir / "poses.txt") ||
      !std::filesystem::exists(data / "kitti/gps/kitti_08.csv")) {
    GTEST_SKIP() << "KITTI 08 poses or GPS absent under " << data.string();
  }
  auto seq = orfield::io::KittiSequence::open(seq_dir);
  ASSERT_TRUE(seq) << seq.status().message();
  auto track = orfield::io::readGpsCsv(data / "kitti/gps/kitti_08.csv");
  auto route = orfield::io::readGpsCsv(data / "kitti/gps/kitti_08_hmi.csv");
  ASSERT_TRUE(track && route);
  auto r = orfield::geo::registerRoute(*track, *route, seq->poses(), seq->times());
  ASSERT_TRUE(r) << r.status().message();
  EXPECT_LT(r->median_residual_m, 1.5) << "offset " << r->time_offset_s << " s, p90 "
                                       << r->p90_residual_m << " yaw " << r->enu_to_poses.yaw;
  EXPECT_GT(r->matched, seq->size() * 9 / 10);
  // The paper's guidance_osm.txt of 08 follows the same streets: ours lies near it.
  ASSERT_TRUE(seq->route().has_value());
  std::vector<double> d;
  for (std::size_t i = 0; i < r->route.size(); i += 20) {
    double best = 1e9;
    for (const auto& q : seq->route()->points)
      best = std::min(best, (q - r->route.points[i]).norm());
    d.push_back(best);
  }
  std::sort(d.begin(), d.end());
  // The paper says its routes sit 3-8 m off the lanes (real OSM offset); a wrong rotation or
  // clock would put them hundreds of metres away.
  EXPECT_LT(d[d.size() / 2], 10.0) << "median distance to the paper's guidance " << d[d.size() / 2];
}

}  // namespace
