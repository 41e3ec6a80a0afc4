// The robustness analysis on a small simulated town: one row per rotation and method, shares in
// [0, 1], the unrotated route planning mostly on the road, the pictures; and the bad inputs
// (no free space, a frame past the end, a bad step); an unreadable scan before the analysed frame
// is recorded, not fatal, and the analysed frame unreadable gives read_failed rows.
#include "orfield/pipeline/runners/robustness.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <map>
#include <sstream>

#include "experiment_run_fixture.hpp"
#include "orfield/log/logging.hpp"

namespace orfield::pipeline {
namespace {

namespace fs = std::filesystem;

std::vector<std::vector<std::string>> csvRows(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::vector<std::string>> out;
  for (std::string l; std::getline(in, l);) {
    std::vector<std::string> cells;
    std::stringstream ss(l);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (!l.empty() && l.back() == ',') cells.emplace_back();
    out.push_back(cells);
  }
  return out;
}

class RobustnessTest : public ::testing::Test {
 protected:
  RobustnessTest() : logger_(log::makeLogger("test", spdlog::level::off)), host_(logger_) {
    host_.setSearchPaths({ORFIELD_PLUGIN_BUILD_DIR});
    root_ = fs::path(::testing::TempDir()) /
            ("orfield_robustness_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  ~RobustnessTest() override { fs::remove_all(root_); }

  config::Experiment load(const std::string& free_space) {
    const fs::path file = root_ / "experiment.yaml";
    std::ofstream(file) << "name: robust\nseed: 3\n"
                           "driver: {plugin: sim, frames: 6}\n"
                           "observation: {free_space: "
                        << free_space
                        << "}\n"
                           "fields:\n  IOr: {plugin: initial}\n"
                           "planners:\n  Bez: {plugin: field_bezier}\n"
                           "ablation: [[IOr, Bez]]\n";
    auto e = config::loadExperiment(file, host_);
    EXPECT_TRUE(e.hasValue()) << e.status().message();
    return e.value();
  }

  core::Expected<std::vector<RobustnessMethodResult>> run(const config::Experiment& e,
                                                          std::int64_t frame, double step_deg) {
    RobustnessOptions options;
    options.frame = frame;
    options.step_deg = step_deg;
    options.out_dir = root_ / "out";
    return runRobustness(e, host_, options, logger_);
  }

  std::shared_ptr<spdlog::logger> logger_;
  plugin::PluginHost host_;
  fs::path root_;
};

TEST(RobustnessGeometry, RotatesTheRouteAboutTheCentre) {
  core::Path route;
  route.points = {{2.0, 1.0}, {3.0, 1.0}};
  const core::Path r = rotateRouteAbout(route, {2.0, 1.0}, M_PI / 2);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_NEAR(r.points[0].x(), 2.0, 1e-12);
  EXPECT_NEAR(r.points[0].y(), 1.0, 1e-12);
  EXPECT_NEAR(r.points[1].x(), 2.0, 1e-12);
  EXPECT_NEAR(r.points[1].y(), 2.0, 1e-12);
}

TEST(RobustnessGeometry, CountsResampledPointsAndTreatsOutsideTheGridAsOutside) {
  const core::GridGeometry g = core::GridGeometry::centred(1.0, 10, 10);  // x, y in (-5, 5]
  core::Grid<std::uint8_t> free(g, 0);
  for (int r = 0; r < 10; ++r) free.at(r, 5) = 1;  // the column y in (-1, 0]
  core::Path path;
  path.points = {{0.0, -0.5}, {4.0, -0.5}};  // on the free column: 9 points every 0.5 m
  InsideCount n = countInsideFreeSpace(path, free);
  EXPECT_EQ(n.points, 9);
  EXPECT_EQ(n.inside, 9);
  path.points = {{0.0, -0.5}, {10.0, -0.5}};  // leaves the grid at x = 5
  n = countInsideFreeSpace(path, free);
  EXPECT_EQ(n.points, 21);
  EXPECT_EQ(n.inside, 11);  // x = 0 .. 5 (x = 5 lies in row 0), the rest outside the grid
  path.points = {{0.0, 2.5}, {1.0, 2.5}};  // beside the free column
  EXPECT_EQ(countInsideFreeSpace(path, free).inside, 0);
}

TEST_F(RobustnessTest, FourRotationsGiveRowsSharesAndPictures) {
  const config::Experiment e = load("labels");
  auto results = run(e, 2, 90.0);
  ASSERT_TRUE(results.hasValue()) << results.status().message();
  ASSERT_EQ(results->size(), 1u);
  EXPECT_EQ(results->front().method, "IOr/Bez");
  EXPECT_EQ(results->front().plans + results->front().failed, 4);
  EXPECT_GE(results->front().inside_share, 0.0);
  EXPECT_LE(results->front().inside_share, 1.0);

  const auto rows = csvRows(root_ / "out" / "robustness.csv");
  ASSERT_EQ(rows.size(), 5u);  // header + 4 rotations x 1 method
  EXPECT_EQ(rows[0], (std::vector<std::string>{"angle_deg", "method", "status", "points", "inside",
                                               "share"}));
  std::map<double, double> share;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), 6u);
    EXPECT_EQ(rows[i][1], "IOr/Bez");
    if (rows[i][5].empty()) continue;
    const double s = std::stod(rows[i][5]);
    EXPECT_GE(s, 0.0);
    EXPECT_LE(s, 1.0);
    EXPECT_LE(std::stoi(rows[i][4]), std::stoi(rows[i][3]));
    share[std::stod(rows[i][0])] = s;
  }
  // sim labels every point: every rotation plans
  EXPECT_EQ(share.size(), 4u);
  for (double a : {0.0, 90.0, 180.0, 270.0}) EXPECT_TRUE(share.count(a)) << a;
  ASSERT_TRUE(share.count(0.0));
  EXPECT_GE(share[0.0], 0.5);  // the true route keeps the path mostly on the road

  EXPECT_TRUE(fs::exists(root_ / "out" / "robustness.png"));
  EXPECT_TRUE(fs::exists(root_ / "out" / "robustness_IOr_Bez.png"));
  std::ifstream md(root_ / "out" / "robustness.md");
  std::stringstream text;
  text << md.rdbuf();
  EXPECT_NE(text.str().find("IOr/Bez"), std::string::npos);
  EXPECT_NE(text.str().find("frame 2"), std::string::npos);
}

TEST_F(RobustnessTest, NoFreeSpaceIsAnErrorNamingTheKey) {
  const config::Experiment e = load("none");
  auto results = run(e, 2, 90.0);
  ASSERT_FALSE(results.hasValue());
  EXPECT_NE(results.status().message().find("observation.free_space"), std::string::npos)
      << results.status().message();
}

TEST_F(RobustnessTest, FramePastTheEndIsAnErrorNamingTheFrame) {
  const config::Experiment e = load("labels");
  auto results = run(e, 50, 90.0);
  ASSERT_FALSE(results.hasValue());
  EXPECT_NE(results.status().message().find("--frame 50"), std::string::npos)
      << results.status().message();
  EXPECT_NE(results.status().message().find("last index 5"), std::string::npos)
      << results.status().message();
}

std::string fileText(const fs::path& file) {
  std::ifstream in(file);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

// Issue 27: robustness read the driver raw, so a bad scan before --frame aborted it where ablate
// records read_failed. Now it reads through FrameStream like every runner.
TEST_F(RobustnessTest, AnUnreadableScanBeforeTheFrameIsRecordedAndTheAnalysisGoesOn) {
  test::writeKittiWithBadScan(root_, 6, 2);
  const fs::path file = root_ / "bad_scan.yaml";
  std::ofstream(file) << "name: bad_scan\nseed: 3\n"
                         "driver: {plugin: replay, root: kitti, sequence: \"05\", "
                         "future_length_m: 20}\n"
                         "observation: {free_space: geometric}\n"
                         "fields:\n  IOr: {plugin: initial}\n"
                         "planners:\n  Bez: {plugin: field_bezier}\n"
                         "ablation: [[IOr, Bez]]\n";
  auto e = config::loadExperiment(file, host_);
  ASSERT_TRUE(e.hasValue()) << e.status().message();

  auto results = run(e.value(), 4, 90.0);
  ASSERT_TRUE(results.hasValue()) << results.status().message();
  const auto rows = csvRows(root_ / "out" / "robustness.csv");
  ASSERT_EQ(rows.size(), 5u);  // header + 4 rotations
  for (std::size_t k = 1; k < rows.size(); ++k) EXPECT_NE(rows[k][2], "read_failed");
  const std::string md = fileText(root_ / "out" / "robustness.md");
  EXPECT_NE(md.find("Frame 2 could not be read"), std::string::npos) << md;
  EXPECT_NE(md.find("000002.bin"), std::string::npos) << md;
  EXPECT_NE(md.find("missing from the scan history"), std::string::npos) << md;

  // The analysed frame itself unreadable: every rotation and method is read_failed.
  auto at_bad = run(e.value(), 2, 90.0);
  ASSERT_TRUE(at_bad.hasValue()) << at_bad.status().message();
  ASSERT_EQ(at_bad->size(), 1u);
  EXPECT_EQ(at_bad->front().plans, 0);
  EXPECT_EQ(at_bad->front().failed, 4);
  const auto failed_rows = csvRows(root_ / "out" / "robustness.csv");
  ASSERT_EQ(failed_rows.size(), 5u);
  for (std::size_t k = 1; k < failed_rows.size(); ++k) EXPECT_EQ(failed_rows[k][2], "read_failed");
  EXPECT_NE(fileText(root_ / "out" / "robustness.md").find("every row is read_failed"),
            std::string::npos);
}

TEST_F(RobustnessTest, StepOutsideTheRangeIsAnErrorNamingTheOption) {
  const config::Experiment e = load("labels");
  for (double step : {0.0, -6.0, 200.0}) {
    auto results = run(e, 2, step);
    ASSERT_FALSE(results.hasValue());
    EXPECT_NE(results.status().message().find("--step-deg"), std::string::npos)
        << results.status().message();
  }
}

}  // namespace
}  // namespace orfield::pipeline
