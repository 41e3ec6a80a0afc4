// drive.jsonl / drive.csv: a record survives the round trip with every field (trajectories with
// their breaks, events), the files hold no NaN, a malformed line is a parse error naming what is
// wrong, the CSV row has the header's columns and a quoted message, and reading back sorts by
// (pair, scene, start), drops duplicates and counts partial lines.
#include "orfield/pipeline/records/drive_record.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "orfield/io/atomic_file.hpp"

namespace orfield::pipeline {
namespace {

DriveRecord sample(int pair, const std::string& scene, int start) {
  DriveRecord r;
  r.method = "IOr./RRT";
  r.field = "initial";
  r.planner = "field_rrt_star";
  r.pair = pair;
  r.scene = scene;
  r.start = start;
  r.status = "ok";
  r.message = "said \"hello\", twice\nthen stopped";
  r.end = "time_limit";
  r.distance_m = 1234.567;
  r.duration_s = 600.25;
  r.interventions = {{"off_road", 2}, {"collision", 0}, {"off_route", 1}, {"no_progress", 3}};
  r.coverage = {0.5, 0.625, 0.75, 0.875};
  for (int i = 0; i <= 30; ++i) r.coverage_curve.push_back(0.5 + i / 80.0);
  r.cross_track_mean_m = 0.42;
  r.cross_track_max_m = std::numeric_limits<double>::quiet_NaN();
  r.cycles = 6000;
  r.late_cycles = 17;
  r.cycle_median_ms = 48.125;
  r.cycle_max_ms = 210.5;
  r.realtime_factor = 0.0;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  r.driven.points = {{0.0, 0.0}, {0.5, 0.001}, {nan, nan}, {10.25, -3.5}};
  r.reference.points = {{0.0, 0.0}, {100.0, 0.0}};
  r.route.points = {{0.1, 0.2}, {99.9, -0.3}};
  r.events = {{12.5, {33.0, -1.25}, "off_road", "5.3 m from the reference"},
              {40.0, {60.0, 2.0}, "no_progress", "no progress for 20 s"}};
  return r;
}

bool sameNumber(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

void expectSamePath(const core::Path& a, const core::Path& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_TRUE(sameNumber(a.points[i].x(), b.points[i].x())) << i;
    EXPECT_TRUE(sameNumber(a.points[i].y(), b.points[i].y())) << i;
  }
}

void expectSame(const DriveRecord& a, const DriveRecord& b) {
  EXPECT_EQ(a.method, b.method);
  EXPECT_EQ(a.field, b.field);
  EXPECT_EQ(a.planner, b.planner);
  EXPECT_EQ(a.pair, b.pair);
  EXPECT_EQ(a.scene, b.scene);
  EXPECT_EQ(a.start, b.start);
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.message, b.message);
  EXPECT_EQ(a.end, b.end);
  EXPECT_EQ(a.distance_m, b.distance_m);
  EXPECT_EQ(a.duration_s, b.duration_s);
  EXPECT_EQ(a.interventions, b.interventions);
  EXPECT_EQ(a.coverage, b.coverage);
  EXPECT_EQ(a.coverage_curve, b.coverage_curve);
  EXPECT_TRUE(sameNumber(a.cross_track_mean_m, b.cross_track_mean_m));
  EXPECT_TRUE(sameNumber(a.cross_track_max_m, b.cross_track_max_m));
  EXPECT_EQ(a.cycles, b.cycles);
  EXPECT_EQ(a.late_cycles, b.late_cycles);
  EXPECT_EQ(a.cycle_median_ms, b.cycle_median_ms);
  EXPECT_EQ(a.cycle_max_ms, b.cycle_max_ms);
  EXPECT_EQ(a.realtime_factor, b.realtime_factor);
  expectSamePath(a.driven, b.driven);
  expectSamePath(a.reference, b.reference);
  expectSamePath(a.route, b.route);
  ASSERT_EQ(a.events.size(), b.events.size());
  for (std::size_t i = 0; i < a.events.size(); ++i) {
    EXPECT_EQ(a.events[i].stamp_s, b.events[i].stamp_s);
    EXPECT_EQ(a.events[i].position_m, b.events[i].position_m);
    EXPECT_EQ(a.events[i].cause, b.events[i].cause);
    EXPECT_EQ(a.events[i].detail, b.events[i].detail);
  }
}

std::filesystem::path tempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("orfield_drive_record_" + name);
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

TEST(DriveRecord, JsonLineRoundTripKeepsEveryFieldAndHoldsNoNaN) {
  const DriveRecord r = sample(1, "town_small", 2);
  const std::string line = toJsonLine(r);
  EXPECT_EQ(line.find('\n'), std::string::npos);
  EXPECT_EQ(line.find("NaN"), std::string::npos);
  EXPECT_EQ(line.find("nan"), std::string::npos);
  auto back = driveRecordFromJsonLine(line);
  ASSERT_TRUE(back) << back.status().toString();
  expectSame(r, *back);
  EXPECT_EQ(back->interventionCount(), 6);
}

TEST(DriveRecord, MalformedLineIsAParseErrorNamingWhatIsWrong) {
  auto cut = driveRecordFromJsonLine(toJsonLine(sample(0, "a", 0)).substr(0, 80));
  ASSERT_FALSE(cut);
  EXPECT_EQ(cut.status().code(), core::StatusCode::kParseError);

  std::string line = toJsonLine(sample(0, "a", 0));
  const auto key = line.find("\"scene\"");
  auto missing = driveRecordFromJsonLine(line.replace(key, 7, "\"sceen\""));
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.status().message().find("'scene'"), std::string::npos)
      << missing.status().message();

  line = toJsonLine(sample(0, "a", 0));
  const auto cycles = line.find("\"cycles\":6000");
  ASSERT_NE(cycles, std::string::npos);
  auto wrong = driveRecordFromJsonLine(line.replace(cycles, 13, "\"cycles\":\"many\""));
  ASSERT_FALSE(wrong);
  EXPECT_NE(wrong.status().message().find("'cycles'"), std::string::npos)
      << wrong.status().message();
}

TEST(DriveRecord, CsvRowHasTheHeaderColumnsAndQuotesTheMessage) {
  const std::string header = driveCsvHeader();
  EXPECT_EQ(header,
            "method,scene,start,status,end,distance_m,duration_s,interventions,off_road,"
            "collision,off_route,no_progress,coverage_2m,coverage_3m,coverage_4m,coverage_5m,"
            "cross_track_mean_m,cross_track_max_m,cycles,late_cycles,cycle_median_ms,"
            "cycle_max_ms,realtime_factor,message");
  const std::string row = toCsvLine(sample(0, "town_small", 1));
  EXPECT_EQ(row,
            "IOr./RRT,town_small,1,ok,time_limit,1234.57,600.25,6,2,0,1,3,0.5000,0.6250,0.7500,"
            "0.8750,0.420,,6000,17,48.125,210.500,0.000,"
            "\"said \"\"hello\"\", twice then stopped\"");
}

TEST(DriveRecord, ReadBackSortsByPairSceneStartDropsDuplicatesAndCountsPartialLines) {
  const auto dir = tempDir("read");
  const std::vector<DriveRecord> records = {sample(1, "b", 0), sample(0, "b", 1), sample(0, "a", 2),
                                            sample(0, "b", 1)};
  ASSERT_TRUE(writeDriveRecordFiles(dir, records).isOk());
  EXPECT_TRUE(std::filesystem::exists(dir / "drive.csv"));
  EXPECT_EQ(readFile(dir / "drive.csv").substr(0, driveCsvHeader().size()), driveCsvHeader());
  std::string jsonl = readFile(dir / "drive.jsonl");
  jsonl += toJsonLine(sample(2, "a", 0)).substr(0, 50) + "\n";  // a killed run's last line
  ASSERT_TRUE(io::writeFileAtomic(dir / "drive.jsonl", jsonl).isOk());

  auto read = readDriveRecords(dir / "drive.jsonl");
  ASSERT_TRUE(read) << read.status().toString();
  EXPECT_EQ(read->dropped_lines, 1);
  ASSERT_EQ(read->records.size(), 4u);
  sortDriveRecords(&read->records);
  ASSERT_EQ(read->records.size(), 3u);
  EXPECT_EQ(read->records[0].pair, 0);
  EXPECT_EQ(read->records[0].scene, "a");
  EXPECT_EQ(read->records[1].scene, "b");
  EXPECT_EQ(read->records[1].start, 1);
  EXPECT_EQ(read->records[2].pair, 1);
  expectSame(read->records[1], records[1]);

  auto none = readDriveRecords(dir / "missing.jsonl");
  ASSERT_TRUE(none);
  EXPECT_TRUE(none->records.empty());
}

}  // namespace
}  // namespace orfield::pipeline
