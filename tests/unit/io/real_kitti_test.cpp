// Real KITTI data (shared/data): sequence 00 scans and poses, sequence 08 route-only, and the
// flatness of the ground when frames 0-5 are aggregated into frame 0. Skips without the data.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "orfield/io/gps_csv.hpp"
#include "orfield/io/kitti_sequence_reader.hpp"

namespace {

const std::filesystem::path kData = ORFIELD_SHARED_DATA_DIR;

#define SKIP_WITHOUT(path)            \
  if (!std::filesystem::exists(path)) \
  GTEST_SKIP() << "real data " << (path).string() << " is absent (shared/data not mounted)"

TEST(RealKitti, Sequence00ReadsSixScansOfAbout120kPoints) {
  const auto dir = kData / "kitti/sequences/00";
  SKIP_WITHOUT(dir);
  auto seq = orfield::io::KittiSequence::open(dir);
  ASSERT_TRUE(seq) << seq.status().message();
  EXPECT_EQ(seq->size(), 4541u);
  ASSERT_TRUE(seq->hasScans());
  for (std::size_t i = 0; i < 6; ++i) {
    auto scan = seq->readScan(i);
    ASSERT_TRUE(scan) << scan.status().message();
    EXPECT_GT(scan->size(), 100000u);
    EXPECT_LT(scan->size(), 140000u);
  }
}

TEST(RealKitti, AggregatedGroundOfFrames0To5IsFlatNearTheCar) {
  const auto dir = kData / "kitti/sequences/00";
  SKIP_WITHOUT(dir);
  auto seq = orfield::io::KittiSequence::open(dir);
  ASSERT_TRUE(seq) << seq.status().message();
  // Ground points 4-12 m ahead/behind, |y| < 3 m, from every frame, expressed in frame 0.
  std::vector<Eigen::Vector3d> pts;
  const orfield::core::Pose3 inv0 = seq->poses()[0].inverse();
  for (std::size_t i = 0; i < 6; ++i) {
    auto scan = seq->readScan(i);
    ASSERT_TRUE(scan);
    const orfield::core::Pose3 to0 = inv0 * seq->poses()[i];
    for (const auto& p : scan->points) {
      const Eigen::Vector3d q = to0 * Eigen::Vector3d(p.x, p.y, p.z);
      if (std::abs(q.y()) < 3.0 && std::abs(q.x()) > 4.0 && std::abs(q.x()) < 12.0 &&
          q.z() < -1.4 && q.z() > -2.1) {
        pts.push_back(q);
      }
    }
  }
  ASSERT_GT(pts.size(), 5000u);
  // Least-squares plane z = a x + b y + c, refitted on its inliers (|r| < 10 cm).
  Eigen::Vector3d abc(0, 0, -1.73);
  for (int iter = 0; iter < 3; ++iter) {
    Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
    Eigen::Vector3d atb = Eigen::Vector3d::Zero();
    for (const auto& q : pts) {
      const Eigen::Vector3d row(q.x(), q.y(), 1.0);
      if (iter > 0 && std::abs(row.dot(abc) - q.z()) > 0.1) continue;
      ata += row * row.transpose();
      atb += row * q.z();
    }
    abc = ata.ldlt().solve(atb);
  }
  std::vector<double> r;
  for (const auto& q : pts)
    r.push_back(std::abs(Eigen::Vector3d(q.x(), q.y(), 1.0).dot(abc) - q.z()));
  std::sort(r.begin(), r.end());
  // The ground sits ~1.73 m below the sensor; 80 % of the aggregate lies within a few cm of one
  // plane (a wrong pose convention tilts or offsets the later frames by decimetres).
  EXPECT_NEAR(abc.z(), -1.73, 0.1);
  EXPECT_LT(r[r.size() / 2], 0.03) << "median residual " << r[r.size() / 2];
  EXPECT_LT(r[r.size() * 8 / 10], 0.06) << "80th percentile residual " << r[r.size() * 8 / 10];
}

TEST(RealKitti, Sequence08IsRouteOnlyWithItsGuidance) {
  const auto dir = kData / "kitti/sequences/08";
  SKIP_WITHOUT(dir);
  auto seq = orfield::io::KittiSequence::open(dir);
  ASSERT_TRUE(seq) << seq.status().message();
  EXPECT_EQ(seq->size(), 4071u);
  EXPECT_FALSE(seq->hasScans());
  ASSERT_TRUE(seq->route().has_value());
  EXPECT_EQ(seq->route()->size(), 6767u);
  EXPECT_NEAR(seq->route()->lengthM(), 3363.0, 20.0);
}

TEST(RealKitti, GpsTrackOfSequence08Parses) {
  const auto file = kData / "kitti/gps/kitti_08.csv";
  SKIP_WITHOUT(file);
  auto gps = orfield::io::readGpsCsv(file);
  ASSERT_TRUE(gps) << gps.status().message();
  EXPECT_EQ(gps->size(), 1704u);
  EXPECT_NEAR(gps->front().lat_deg, 48.985, 0.01);
}

}  // namespace
