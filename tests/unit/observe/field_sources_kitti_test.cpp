// A real KITTI frame (sequence 00, scan 0) through the observation pipeline and every classic
// field source. Skips when ../shared/data is absent. The .bin is read by a tiny local helper
// (N x 4 float32); the full observation aggregates the sequence's scans with its poses.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "orfield/observe/observer.hpp"
#include "test_support/scenes.hpp"

namespace {

namespace fs = std::filesystem;
using orfield::core::Pose3;

const fs::path kSeq = fs::path(ORFIELD_SHARED_DATA_DIR) / "kitti/sequences/00";

orfield::core::PointCloud readBin(const fs::path& file) {
  orfield::core::PointCloud cloud;
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  if (!in) return cloud;
  const auto bytes = static_cast<std::size_t>(in.tellg());
  cloud.points.resize(bytes / sizeof(orfield::core::PointXYZI));
  in.seekg(0);
  in.read(reinterpret_cast<char*>(cloud.points.data()),
          static_cast<std::streamsize>(cloud.points.size() * sizeof(orfield::core::PointXYZI)));
  return cloud;
}

Pose3 readRow12(std::istringstream& s) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) s >> m(r, c);
  }
  Pose3 p;
  p.matrix() = m;
  return p;
}

// LiDAR poses: Tr^-1 * P_i * Tr with the camera poses of poses.txt and Tr of calib.txt.
std::vector<Pose3> lidarPoses(std::size_t count) {
  Pose3 tr = Pose3::Identity();
  std::ifstream calib(kSeq / "calib.txt");
  for (std::string line; std::getline(calib, line);) {
    if (line.rfind("Tr:", 0) == 0) {
      std::istringstream s(line.substr(3));
      tr = readRow12(s);
    }
  }
  std::vector<Pose3> poses;
  std::ifstream in(kSeq / "poses.txt");
  for (std::string line; poses.size() < count && std::getline(in, line);) {
    std::istringstream s(line);
    poses.push_back(tr.inverse() * readRow12(s) * tr);
  }
  return poses;
}

TEST(FieldSourcesOnKitti, EverySourceRunsOnARealFrame) {
  const fs::path scan0 = kSeq / "velodyne/000000.bin";
  if (!fs::exists(scan0)) GTEST_SKIP() << "no KITTI data at " << scan0 << " (shared data absent)";
  std::vector<fs::path> scans;
  for (int i = 0;
       fs::exists(kSeq / "velodyne" /
                  (std::string(6 - std::to_string(i).size(), '0') + std::to_string(i) + ".bin"));
       ++i) {
    scans.push_back(kSeq / "velodyne" /
                    (std::string(6 - std::to_string(i).size(), '0') + std::to_string(i) + ".bin"));
  }
  const auto poses = lidarPoses(scans.size());
  ASSERT_EQ(poses.size(), scans.size());

  auto frame = std::make_shared<orfield::core::Frame>();
  frame->sequence = "00";
  frame->cloud = readBin(scan0);
  ASSERT_GT(frame->cloud.size(), 100000u);
  frame->pose = poses[0];
  // No OSM route ships for sequence 00: the route runs straight ahead along the road.
  auto route = std::make_shared<orfield::core::Path>();
  for (double s = -40; s <= 60; s += 0.5) route->points.push_back({s, 0.0});
  frame->route = route;
  orfield::core::GroundTruth gt;
  std::vector<orfield::core::Frame> others(scans.size());
  std::vector<const orfield::core::Frame*> ptrs;
  for (std::size_t i = 1; i < scans.size(); ++i) {
    others[i].cloud = readBin(scans[i]);
    others[i].pose = poses[i];
    ptrs.push_back(&others[i]);
  }
  gt.full_observation = orfield::observe::aggregateScans(*frame, ptrs);
  frame->ground_truth = gt;

  orfield::observe::ObserverParams params;
  params.free_space = orfield::observe::FreeSpaceSource::kGeometric;
  orfield::observe::Observer observer(params);
  auto obs = observer.observe(frame);
  ASSERT_TRUE(obs.hasValue()) << obs.status().message();
  ASSERT_TRUE(obs->free_space && obs->full_free_space);
  std::size_t free_cells = 0;
  for (auto v : obs->free_space->values()) free_cells += v;
  // The road around the ego is free; a real scan is not free everywhere.
  EXPECT_EQ(obs->free_space->at(obs->geometry.cellOf({5.0, 0.0})), 1);
  EXPECT_GT(free_cells, 3000u);
  EXPECT_LT(free_cells, obs->geometry.cellCount() / 2);

  orfield_test::LoadedSources loaded;
  const std::string dir = ORFIELD_PLUGIN_BUILD_DIR;
  YAML::Node full;
  full["observation"] = "full";
  YAML::Node masked;
  masked["source"] = "IOr";
  struct Case {
    std::string id, type;
    YAML::Node params;
  };
  const std::vector<Case> cases = {{"Ne", "nearest", {}},       {"IOr", "initial", {}},
                                   {"Di", "dijkstra", {}},      {"Di_full", "dijkstra", full},
                                   {"Gr", "gradient", {}},      {"Gr_full", "gradient", full},
                                   {"FS_IOr", "masked", masked}};
  for (const Case& c : cases) {
    auto src = orfield_test::loadField(&loaded, dir, c.id, c.type, c.params);
    ASSERT_TRUE(src) << c.id;
    orfield::core::OrField field;
    const auto st = src->compute(*obs, &field);
    ASSERT_TRUE(st.isOk()) << c.id << ": " << st.message();
    EXPECT_TRUE(field.validate().isOk()) << c.id;
    // On the road ahead (x 4..12 m, |y| < 1.5 m) every source points forward on average.
    Eigen::Vector2f mean = Eigen::Vector2f::Zero();
    int cells = 0;
    for (double x = 4.0; x <= 12.0; x += 0.16) {
      for (double y = -1.5; y <= 1.5; y += 0.16) {
        mean += field.at(obs->geometry.cellOf({x, y}));
        ++cells;
      }
    }
    mean /= static_cast<float>(cells);
    EXPECT_GT(mean.x(), 0.5f) << c.id << " " << mean.transpose();
  }
}

}  // namespace
