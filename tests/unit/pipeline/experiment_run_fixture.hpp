// Shared fixture of the pipeline tests that run an experiment end to end (ablation, drive, serve,
// shard seek): a silent logger, a plugin host that finds the built plugins, and a fresh temporary
// root folder per test, "orfield_<what>_<pid>_<test name>" under ::testing::TempDir(), removed
// when the test ends; plus readLines(), the lines of a text file the run wrote, and
// writeKittiWithBadScan(), a small KITTI sequence for the replay driver with one unreadable scan.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "orfield/config/experiment.hpp"
#include "orfield/io/kitti_scan.hpp"
#include "orfield/io/kitti_sequence.hpp"
#include "orfield/log/logging.hpp"
#include "orfield/plugin/plugin_host.hpp"

namespace orfield::pipeline::test {

// The lines of `file` without their line ends; none when it cannot be read.
inline std::vector<std::string> readLines(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

// <root>/kitti/sequences/05: `frames` lidar poses 1 m apart along +x, a straight OSM route, one
// point per scan, and scan `bad` truncated (15 bytes), so the replay driver names it and skips it.
inline void writeKittiWithBadScan(const std::filesystem::path& root, int frames, int bad) {
  const std::filesystem::path seq = root / "kitti" / "sequences" / "05";
  std::filesystem::create_directories(seq / "velodyne");
  const io::KittiCalib calib = io::kittiOdometryCalib();
  std::vector<core::Pose3> lidar;
  for (int i = 0; i < frames; ++i) {
    core::Pose3 p = core::Pose3::Identity();
    p.translation() << 1.0 * i, 0.0, 0.0;
    lidar.push_back(p);
  }
  std::ofstream(seq / "calib.txt") << io::formatCalib(calib);
  std::ofstream(seq / "poses.txt") << io::formatPoses(io::lidarToCameraPoses(lidar, calib.tr));
  core::Path route;
  route.points = {{-5.0, 0.0}, {100.0, 0.0}};
  std::ofstream(seq / "guidance_osm.txt") << io::formatGuidance(route);
  core::PointCloud cloud;
  cloud.points = {{5.f, 0.f, -1.7f, 0.2f}};
  for (int i = 0; i < frames; ++i) {
    char name[32];
    std::snprintf(name, sizeof(name), "%06d.bin", i);
    std::ofstream(seq / "velodyne" / name, std::ios::binary)
        << (i == bad ? std::string("fifteen bytes..") : io::encodeVelodyneBin(cloud));
  }
}

class ExperimentRunTest : public ::testing::Test {
 protected:
  // `what` names the folder: "orfield_<what>_<pid>_<test name>", emptied before the test.
  explicit ExperimentRunTest(const std::string& what)
      : logger_(log::makeLogger("test", spdlog::level::off)), host_(logger_) {
    host_.setSearchPaths({ORFIELD_PLUGIN_BUILD_DIR});
    root_ = std::filesystem::path(::testing::TempDir()) /
            ("orfield_" + what + "_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(root_);
    std::filesystem::create_directories(root_);
  }
  ~ExperimentRunTest() override { std::filesystem::remove_all(root_); }

  // Writes `text` to root_/`file_name` and loads it as an experiment, expecting it to load.
  config::Experiment loadExperimentText(const std::string& text, const std::string& file_name) {
    const std::filesystem::path file = root_ / file_name;
    std::ofstream(file) << text;
    auto e = config::loadExperiment(file, host_);
    EXPECT_TRUE(e.hasValue()) << e.status().message();
    return e.value();
  }

  std::shared_ptr<spdlog::logger> logger_;
  plugin::PluginHost host_;
  std::filesystem::path root_;
};

}  // namespace orfield::pipeline::test
