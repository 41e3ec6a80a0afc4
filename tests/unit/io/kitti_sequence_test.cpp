// poses.txt / calib.txt / times.txt / guidance_osm.txt and the sequence reader.
#include <gtest/gtest.h>

#include "orfield/io/kitti_scan.hpp"
#include "orfield/io/kitti_sequence.hpp"
#include "orfield/io/kitti_sequence_reader.hpp"
#include "test_dir.hpp"

namespace {

using orfield::core::Pose3;

std::vector<Pose3> someLidarPoses(int n) {
  std::vector<Pose3> out;
  for (int i = 0; i < n; ++i) {
    Pose3 p = Pose3::Identity();
    p.translation() = Eigen::Vector3d(10.0 + i, 5.0 + 0.5 * i, 1.73);
    p.linear() = Eigen::AngleAxisd(0.3 + 0.05 * i, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    out.push_back(p);
  }
  return out;
}

void writeSequence(const std::filesystem::path& dir, int poses, int scans, int labels) {
  const auto calib = orfield::io::kittiOdometryCalib();
  const auto lidar = someLidarPoses(poses);
  orfield_test::writeText(dir / "calib.txt", orfield::io::formatCalib(calib));
  orfield_test::writeText(dir / "poses.txt", orfield::io::formatPoses(
                                                 orfield::io::lidarToCameraPoses(lidar, calib.tr)));
  orfield::core::PointCloud c;
  c.points = {{1.f, 0.f, 0.f, 0.2f}, {2.f, 0.f, 0.f, 0.3f}};
  c.labels = {40u, 40u};
  for (int i = 0; i < scans; ++i) {
    char name[32];
    std::snprintf(name, sizeof(name), "%06d", i);
    orfield_test::writeText(dir / "velodyne" / (std::string(name) + ".bin"),
                            orfield::io::encodeVelodyneBin(c));
    if (i < labels) {
      orfield_test::writeText(dir / "labels" / (std::string(name) + ".label"),
                              orfield::io::encodeLabels(c));
    }
  }
}

TEST(KittiPoses, LidarPosesRoundTripThroughCameraPosesAndCalib) {
  auto dir = orfield_test::freshDir("seq");
  writeSequence(dir, 5, 0, 0);
  auto calib = orfield::io::readCalib(dir / "calib.txt");
  ASSERT_TRUE(calib) << calib.status().message();
  auto cam = orfield::io::readPoses(dir / "poses.txt");
  ASSERT_TRUE(cam) << cam.status().message();
  ASSERT_EQ(cam->size(), 5u);
  EXPECT_TRUE(cam->front().isIdentity(1e-9));
  const auto lidar = orfield::io::cameraToLidarPoses(*cam, calib->tr);
  const auto truth = someLidarPoses(5);
  for (int i = 0; i < 5; ++i) {
    const Pose3 rel = truth[0].inverse() * truth[i];
    EXPECT_LT((lidar[i].translation() - rel.translation()).norm(), 1e-6) << i;
    EXPECT_LT((lidar[i].linear() - rel.linear()).norm(), 1e-6) << i;
  }
  // KITTI's Tr: LiDAR x forward is camera z forward.
  EXPECT_NEAR(calib->tr(2, 0), 1.0, 1e-3);
  std::filesystem::remove_all(dir);
}

TEST(KittiPoses, RejectsAPoseLineWithElevenNumbersNamingFileAndLine) {
  auto dir = orfield_test::freshDir("seq");
  orfield_test::writeText(dir / "poses.txt", "1 0 0 0 0 1 0 0 0 0 1 0\n1 0 0 0 0 1 0 0 0 0 1\n");
  auto cam = orfield::io::readPoses(dir / "poses.txt");
  ASSERT_FALSE(cam);
  EXPECT_NE(cam.status().message().find("poses.txt:2"), std::string::npos)
      << cam.status().message();
  std::filesystem::remove_all(dir);
}

// Issue 16 item 3: a singular first pose (12 zeros) gave NaN rows that vanished.
TEST(KittiPoses, RejectsPosesThatAreNotRigidTransformsNamingFileAndLine) {
  auto dir = orfield_test::freshDir("seq");
  const std::string good = "1 0 0 0 0 1 0 0 0 0 1 0\n";
  const std::pair<const char*, const char*> cases[] = {
      {"0 0 0 0 0 0 0 0 0 0 0 0\n", "determinant 0"},            // singular
      {"2 0 0 0 0 2 0 0 0 0 2 0\n", "determinant 8"},            // scaled
      {"1 0 0 0 0 1 0 0 0 0 -1 0\n", "determinant -1"},          // a reflection
      {"1 0.1 0 0 0 1 0 0 0 0 1 0\n", "max |R^T R - I| = 0.1"},  // sheared
      {"1 0 0 nan 0 1 0 0 0 0 1 0\n", "'nan' is not a finite number"},
      {"1 0 0 0 0 1 0 inf 0 0 1 0\n", "'inf' is not a finite number"}};
  for (const auto& [line, expected] : cases) {
    orfield_test::writeText(dir / "poses.txt", good + line);
    auto cam = orfield::io::readPoses(dir / "poses.txt");
    ASSERT_FALSE(cam) << line;
    EXPECT_NE(cam.status().message().find("poses.txt:2"), std::string::npos)
        << cam.status().message();
    EXPECT_NE(cam.status().message().find(expected), std::string::npos) << cam.status().message();
  }
  // A rotation about z by 30 degrees, to KITTI's 1e-6 precision, is rigid.
  orfield_test::writeText(dir / "poses.txt", good + "0.866025 -0.5 0 3 0.5 0.866025 0 4 0 0 1 0\n");
  auto ok = orfield::io::readPoses(dir / "poses.txt");
  ASSERT_TRUE(ok) << ok.status().message();
  EXPECT_EQ(ok->size(), 2u);
  std::filesystem::remove_all(dir);
}

// Issue 16 item 8: a pose at 1e300 m parsed as a finite number and was accepted.
TEST(KittiPoses, RejectsAnImplausibleTranslationNamingFileLineAndBound) {
  auto dir = orfield_test::freshDir("seq");
  const std::string good = "1 0 0 0 0 1 0 0 0 0 1 0\n";
  for (const char* line : {"1 0 0 1e300 0 1 0 0 0 0 1 0\n", "1 0 0 0 0 1 0 0 0 0 1 -2e7\n"}) {
    orfield_test::writeText(dir / "poses.txt", good + line);
    auto cam = orfield::io::readPoses(dir / "poses.txt");
    ASSERT_FALSE(cam) << line;
    const std::string& m = cam.status().message();
    EXPECT_NE(m.find("poses.txt:2: translation"), std::string::npos) << m;
    EXPECT_NE(m.find("not a plausible coordinate (|value| <= 1e+07 m"), std::string::npos) << m;
  }
  // 9000 km is far, but plausible.
  orfield_test::writeText(dir / "poses.txt", good + "1 0 0 9e6 0 1 0 0 0 0 1 0\n");
  EXPECT_TRUE(orfield::io::readPoses(dir / "poses.txt"));
  std::filesystem::remove_all(dir);
}

TEST(KittiTimes, RejectsANonNumberAndTimeGoingBackwards) {
  auto dir = orfield_test::freshDir("seq");
  orfield_test::writeText(dir / "t1.txt", "0.0\n0.1\nabc\n");
  auto t1 = orfield::io::readTimes(dir / "t1.txt");
  ASSERT_FALSE(t1);
  EXPECT_NE(t1.status().message().find("t1.txt:3: 'abc'"), std::string::npos)
      << t1.status().message();
  orfield_test::writeText(dir / "t2.txt", "0.0\n0.2\n0.1\n");
  EXPECT_FALSE(orfield::io::readTimes(dir / "t2.txt"));
  std::filesystem::remove_all(dir);
}

TEST(KittiGuidance, RoundTripsARoute) {
  auto dir = orfield_test::freshDir("seq");
  orfield::core::Path route;
  route.points = {{0.0, 0.0}, {0.5, 0.0}, {1.0, 0.25}};
  orfield_test::writeText(dir / "guidance_osm.txt", orfield::io::formatGuidance(route));
  auto read = orfield::io::readGuidance(dir / "guidance_osm.txt");
  ASSERT_TRUE(read) << read.status().message();
  ASSERT_EQ(read->size(), 3u);
  EXPECT_DOUBLE_EQ(read->points[2].y(), 0.25);
  std::filesystem::remove_all(dir);
}

// Issue 16 item 8: route points at 1e300 or NaN, and one far vertex among 0.5 m steps (a
// guidance file whose extent made a 725 MB file downstream), were accepted.
TEST(KittiGuidance, RejectsNonFiniteImplausibleAndFarVerticesNamingFileAndLine) {
  auto dir = orfield_test::freshDir("seq");
  const std::pair<const char*, const char*> cases[] = {
      {"0 0 0\n0.5 0 0\n1e300 0 0\n", "guidance_osm.txt:3: route point coordinate 1e+300 m"},
      {"0 0 0\n0.5 nan 0\n", "guidance_osm.txt:2: 'nan' is not a finite number"},
      {"0 0 0\n0.5 0 0\n1 inf 0\n", "guidance_osm.txt:3: 'inf' is not a finite number"},
      {"0 0 0\n0.5 0 0\n1 0 0\n1 5000 0\n1.5 0 0\n",
       "guidance_osm.txt:4: route vertex 3 (1.000, 5000.000) is 5000.0 m from the previous one, "
       "more than 1000 m"}};
  for (const auto& [text, expected] : cases) {
    orfield_test::writeText(dir / "guidance_osm.txt", text);
    auto read = orfield::io::readGuidance(dir / "guidance_osm.txt");
    ASSERT_FALSE(read) << text;
    EXPECT_NE(read.status().message().find(expected), std::string::npos) << read.status().message();
  }
  // A 900 m straight segment (a long OSM way) is plausible.
  orfield_test::writeText(dir / "guidance_osm.txt", "0 0 0\n900 0 0\n");
  EXPECT_TRUE(orfield::io::readGuidance(dir / "guidance_osm.txt"));
  std::filesystem::remove_all(dir);
}

TEST(KittiSequenceReader, OpensARouteOnlySequenceWithoutScans) {
  auto dir = orfield_test::freshDir("seq");
  writeSequence(dir, 4, 0, 0);
  auto seq = orfield::io::KittiSequence::open(dir);
  ASSERT_TRUE(seq) << seq.status().message();
  EXPECT_EQ(seq->size(), 4u);
  EXPECT_FALSE(seq->hasScans());
  EXPECT_NEAR(seq->times()[3], 0.3, 1e-12);
  EXPECT_FALSE(seq->readScan(0));
  std::filesystem::remove_all(dir);
}

TEST(KittiSequenceReader, RejectsFewerPosesThanScans) {
  auto dir = orfield_test::freshDir("seq");
  writeSequence(dir, 2, 3, 0);
  auto seq = orfield::io::KittiSequence::open(dir);
  ASSERT_FALSE(seq);
  EXPECT_NE(seq.status().message().find("2 poses, fewer than the 3 scans"), std::string::npos)
      << seq.status().message();
  std::filesystem::remove_all(dir);
}

TEST(KittiSequenceReader, RejectsLabelsMissingForSomeScans) {
  auto dir = orfield_test::freshDir("seq");
  writeSequence(dir, 3, 3, 2);
  auto seq = orfield::io::KittiSequence::open(dir);
  ASSERT_FALSE(seq);
  EXPECT_NE(seq.status().message().find("2 label files but"), std::string::npos)
      << seq.status().message();
  std::filesystem::remove_all(dir);
}

TEST(KittiSequenceReader, ReadsScansWithLabels) {
  auto dir = orfield_test::freshDir("seq");
  writeSequence(dir, 3, 3, 3);
  auto seq = orfield::io::KittiSequence::open(dir);
  ASSERT_TRUE(seq) << seq.status().message();
  auto scan = seq->readScan(2);
  ASSERT_TRUE(scan) << scan.status().message();
  EXPECT_EQ(scan->size(), 2u);
  EXPECT_TRUE(scan->hasLabels());
  std::filesystem::remove_all(dir);
}

}  // namespace
