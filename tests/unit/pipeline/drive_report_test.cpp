// The drive report from synthetic records (two methods x one scene x two starts, and a failed
// drive): the pictures exist and decode at the expected size with the methods' colours, the
// town raster shows under the map, summary.md holds the hand-computed means, cause totals and
// cycle statistics, and the failed drive is listed with its message.
#include "orfield/pipeline/reports/drive_report.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "orfield/pipeline/reports/method_style.hpp"

namespace orfield::pipeline {
namespace {

core::Path rectangle(double x0, double y0, double x1, double y1) {
  core::Path p;
  p.points = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}, {x0, y0}};
  return p;
}

DriveRecord drive(const std::string& method, int pair, int start, std::array<double, 4> coverage,
                  std::map<std::string, int> interventions) {
  DriveRecord r;
  r.method = method;
  r.pair = pair;
  r.scene = "town";
  r.start = start;
  r.end = "finished";
  for (const auto& [cause, n] : interventions) r.interventions[cause] = n;
  r.coverage = coverage;
  for (int i = 0; i <= 30; ++i)
    r.coverage_curve.push_back(coverage[0] + i / 30.0 * (coverage[3] - coverage[0]));
  r.reference = rectangle(0, 0, 100, 60);
  r.route = rectangle(2, 2, 98, 58);
  const double d = pair == 0 ? 1.0 : 3.0;
  r.driven = rectangle(d, d, 100 - d, 60 - d);
  r.events = {{10.0, {100 - d, 30.0}, "off_road", "test"}};
  return r;
}

std::vector<DriveRecord> records() {
  std::vector<DriveRecord> out = {
      drive("A", 0, 0, {0.5, 0.6, 0.7, 0.8}, {{"off_road", 1}, {"no_progress", 2}}),
      drive("A", 0, 1, {0.7, 0.8, 0.9, 1.0}, {{"collision", 1}}),
      drive("B", 1, 0, {0.2, 0.3, 0.4, 0.5}, {{"off_route", 5}}),
      drive("B", 1, 1, {0.4, 0.5, 0.6, 0.7}, {}),
      drive("B", 1, 2, {0.9, 0.9, 0.9, 0.9}, {{"off_road", 9}})};
  const std::array<std::array<double, 6>, 4> timing = {{{1000, 10, 40, 120, 500, 100},
                                                        {1000, 30, 60, 150, 700, 140},
                                                        {500, 250, 150, 400, 300, 80},
                                                        {500, 150, 90, 300, 350, 90}}};
  for (std::size_t i = 0; i < timing.size(); ++i) {
    out[i].cycles = static_cast<int>(timing[i][0]);
    out[i].late_cycles = static_cast<int>(timing[i][1]);
    out[i].cycle_median_ms = timing[i][2];
    out[i].cycle_max_ms = timing[i][3];
    out[i].distance_m = timing[i][4];
    out[i].duration_s = timing[i][5];
  }
  out[4].status = "failed";  // excluded from every mean and total
  out[4].end = "failed";
  out[4].message = "planner crashed: out of memory";
  return out;
}

DriveReportInfo info() {
  DriveReportInfo i;
  i.name = "smoke";
  i.methods = {"A", "B"};
  i.realtime_mode = "real time (x1.0)";
  i.time_limit_s = 600.0;
  return i;
}

std::filesystem::path tempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("orfield_drive_report_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::string readFile(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int countColour(const cv::Mat& bgr, observe::Rgb c) {
  int n = 0;
  for (int row = 0; row < bgr.rows; ++row) {
    for (int col = 0; col < bgr.cols; ++col) {
      const cv::Vec3b px = bgr.at<cv::Vec3b>(row, col);
      if (px[2] == c[0] && px[1] == c[1] && px[0] == c[2]) ++n;
    }
  }
  return n;
}

TEST(DriveReport, WritesPicturesThatDecodeAtTheirSizeWithTheMethodColours) {
  const auto dir = tempDir("pictures");
  ASSERT_TRUE(writeDriveReport(dir, records(), info()).isOk());
  const cv::Mat coverage = cv::imread((dir / "coverage_town.png").string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(coverage.empty());
  EXPECT_EQ(coverage.cols, 900);
  EXPECT_EQ(coverage.rows, 600);
  EXPECT_GT(countColour(coverage, methodColour(0)), 100);
  EXPECT_GT(countColour(coverage, methodColour(1)), 100);
  // Extent 100 x 60 m plus 15 m each side at 1200 px: 1200 / 130 px/m, 90 m high -> 831 rows.
  const cv::Mat map = cv::imread((dir / "map_town.png").string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(map.empty());
  EXPECT_EQ(map.cols, 1200);
  EXPECT_EQ(map.rows, 831);
  EXPECT_GT(countColour(map, methodColour(0)), 100);
  EXPECT_GT(countColour(map, methodColour(1)), 100);
  // Without a town raster the ground is plain grey; (50, 30) m, the centre, is left bare.
  const cv::Vec3b centre = map.at<cv::Vec3b>(415, 600);
  EXPECT_EQ(centre, cv::Vec3b(64, 64, 64));
}

TEST(DriveReport, DrawsTheTownRasterUnderTheMap) {
  const auto dir = tempDir("raster");
  DriveReportInfo i = info();
  SceneBackground bg;
  bg.width = 240;
  bg.height = 160;
  bg.origin_m = {-10.0, -10.0};
  bg.cell_m = 0.5;
  for (int k = 0; k < bg.width * bg.height; ++k) bg.rgb.insert(bg.rgb.end(), {90, 140, 60});
  i.backgrounds["town"] = bg;
  ASSERT_TRUE(writeDriveReport(dir, records(), i).isOk());
  const cv::Mat map = cv::imread((dir / "map_town.png").string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(map.empty());
  EXPECT_EQ(map.at<cv::Vec3b>(415, 600), cv::Vec3b(60, 140, 90));  // BGR

  i.backgrounds["town"].rgb.pop_back();
  const core::Status bad = writeDriveReport(dir, records(), i);
  ASSERT_FALSE(bad.isOk());
  EXPECT_NE(bad.message().find("town"), std::string::npos);
}

TEST(DriveReport, SummaryHoldsTheHandComputedMeansTotalsAndFailures) {
  const auto dir = tempDir("summary");
  ASSERT_TRUE(writeDriveReport(dir, records(), info()).isOk());
  const std::string md = readFile(dir / "summary.md");
  EXPECT_NE(md.find("Mode: real time (x1.0); time limit 600 s"), std::string::npos) << md;
  EXPECT_NE(md.find("Drives: 5 (4 ran, 1 failed)"), std::string::npos) << md;
  // A: coverage (0.5 + 0.7) / 2 ... at 2/3/4/5 m; (3 + 1) / 2 interventions per drive.
  EXPECT_NE(md.find("| A | 2 | 60.0 | 70.0 | 80.0 | 90.0 | 2.00 |"), std::string::npos) << md;
  // B: the failed drive is not in the means: (0.2 + 0.4) / 2 ...; (5 + 0) / 2.
  EXPECT_NE(md.find("| B | 2 | 30.0 | 40.0 | 50.0 | 60.0 | 2.50 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| town | A | 1 | 1 | 0 | 2 | 4 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| town | B | 0 | 0 | 5 | 0 | 5 |"), std::string::npos) << md;
  // Cycles 1000 + 1000, late 10 + 30 (2.0 %), median of 40 and 60, max 150, 500 + 700 m.
  EXPECT_NE(md.find("| town | A | 2000 | 40 | 2.0 | 50.0 | 150.0 | 1200.0 | 240.0 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| town | B | 1000 | 400 | 40.0 | 120.0 | 400.0 | 650.0 | 170.0 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("* B, scene town, start 2: planner crashed: out of memory"), std::string::npos)
      << md;
  EXPECT_NE(md.find("(coverage_town.png)"), std::string::npos);
  EXPECT_NE(md.find("(map_town.png)"), std::string::npos);
}

}  // namespace
}  // namespace orfield::pipeline
