// `orfield drive` end to end on a tiny town: one record per method x scene x start with the
// report files, a killed run resumed with no lost or duplicated drives, shards merged into the
// single run, and a planner that always fails costs interventions, not the run.
#include "orfield/pipeline/runners/drive.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "experiment_run_fixture.hpp"
#include "orfield/pipeline/records/drive_record.hpp"
#include "orfield/pipeline/runners/merge.hpp"

namespace orfield::pipeline {
namespace {

namespace fs = std::filesystem;
using test::readLines;

class DriveTest : public test::ExperimentRunTest {
 protected:
  DriveTest() : ExperimentRunTest("drive") {
    std::ofstream(root_ / "tiny.yaml") << "seed: 3\ntown: {size_m: 150.0, block_m: 60.0}\n"
                                          "lidar: {model: livox_mid360, livox_points: 8000}\n"
                                          "interventions: {no_progress_s: 3.0}\n";
  }

  config::Experiment load(const std::string& ablation) {
    return loadExperimentText(
        std::string("name: tiny\nseed: 1\ndriver: {plugin: sim}\n"
                    "observation: {free_space: labels}\n"
                    "evaluation: {metrics: none}\n"
                    "drive: {scenes: [{id: tiny, sim: tiny.yaml}], starts: 2,\n"
                    "        time_limit_s: 6, realtime_factor: 0}\n"
                    "fields: {IOr: {plugin: initial}}\n"
                    "planners: {Bez: {plugin: field_bezier}}\n") +
            "ablation: " + ablation + "\n",
        "drive.yaml");
  }

  core::Expected<DriveSummary> run(const config::Experiment& e, const std::string& out,
                                   DriveOptions options = {}) {
    options.out_dir = root_ / out;
    options.progress = false;
    fs::create_directories(options.out_dir);
    return runDrive(e, host_, options, logger_);
  }

  // drive.csv without the cycle-time columns (wall clock).
  static std::vector<std::string> stableColumns(const fs::path& dir) {
    std::vector<std::string> out;
    for (const std::string& l : readLines(dir / "drive.csv")) {
      std::stringstream ss(l);
      std::string cell, kept;
      for (int c = 0; c < 20 && std::getline(ss, cell, ','); ++c) kept += cell + ",";
      out.push_back(kept);
    }
    return out;
  }
};

TEST_F(DriveTest, WritesOneRecordPerMethodSceneAndStartWithTheReport) {
  const config::Experiment e = load("[[IOr, Bez]]");
  auto s = run(e, "single");
  ASSERT_TRUE(s.hasValue()) << s.status().message();
  EXPECT_EQ(s->records, 2);
  EXPECT_EQ(s->drives_failed, 0);
  const auto csv = readLines(root_ / "single" / "drive.csv");
  ASSERT_EQ(csv.size(), 3u);
  EXPECT_EQ(csv[1].rfind("IOr/Bez,tiny,0,ok,", 0), 0u) << csv[1];
  auto records = readDriveRecords(root_ / "single" / "drive.jsonl");
  ASSERT_TRUE(records.hasValue());
  for (const DriveRecord& r : records->records) {
    EXPECT_GT(r.distance_m, 5.0) << r.start;  // it drove
    EXPECT_GT(r.reference.size(), 100u);
    EXPECT_EQ(r.coverage_curve.size(), 31u);
    EXPECT_NEAR(r.duration_s, 6.0, 0.11);
  }
  EXPECT_TRUE(fs::exists(root_ / "single" / "summary.md"));
  EXPECT_TRUE(fs::exists(root_ / "single" / "coverage_tiny.png"));
  EXPECT_TRUE(fs::exists(root_ / "single" / "map_tiny.png"));
}

TEST_F(DriveTest, AKilledRunResumesWithoutLostOrDuplicatedDrives) {
  const config::Experiment e = load("[[IOr, Bez], [none, Bez]]");
  ASSERT_TRUE(run(e, "single").hasValue());
  const auto all = readLines(root_ / "single" / "drive.jsonl");
  ASSERT_EQ(all.size(), 4u);
  fs::create_directories(root_ / "killed");
  {
    std::ofstream out(root_ / "killed" / "drive.jsonl");
    out << all[0] << "\n" << all[1].substr(0, all[1].size() / 2);  // killed while writing
  }
  auto s = run(e, "killed");
  ASSERT_TRUE(s.hasValue()) << s.status().message();
  EXPECT_EQ(s->drives_resumed, 1);
  EXPECT_EQ(s->drives_run, 3);
  EXPECT_EQ(s->records, 4);
  EXPECT_EQ(stableColumns(root_ / "killed"), stableColumns(root_ / "single"));
}

TEST_F(DriveTest, ShardsMergeIntoTheSingleRun) {
  const config::Experiment e = load("[[IOr, Bez]]");
  ASSERT_TRUE(run(e, "single").hasValue());
  std::vector<fs::path> shards;
  for (int i = 0; i < 2; ++i) {
    DriveOptions o;
    o.shard = {i, 2};
    ASSERT_TRUE(run(e, "s" + std::to_string(i), o).hasValue());
    shards.push_back(root_ / ("s" + std::to_string(i)));
  }
  fs::create_directories(root_ / "merged");
  auto m = mergeRuns(shards, root_ / "merged", logger_);
  ASSERT_TRUE(m.hasValue()) << m.status().message();
  EXPECT_TRUE(m->drives);
  EXPECT_EQ(m->rows, 2u);
  EXPECT_EQ(stableColumns(root_ / "merged"), stableColumns(root_ / "single"));
}

TEST_F(DriveTest, APlannerThatAlwaysFailsCostsInterventionsNotTheRun) {
  // Field-Bezier without a field fails every call: the car never gets a plan and stands.
  const config::Experiment e = load("[[none, Bez]]");
  DriveOptions o;
  o.starts = 1;
  auto s = run(e, "failing", o);
  ASSERT_TRUE(s.hasValue()) << s.status().message();
  auto records = readDriveRecords(root_ / "failing" / "drive.jsonl");
  ASSERT_TRUE(records.hasValue());
  ASSERT_EQ(records->records.size(), 1u);
  const DriveRecord& r = records->records.front();
  EXPECT_EQ(r.status, "ok");
  EXPECT_GE(r.interventions.at("no_progress"), 1);
  EXPECT_NE(r.message.find("cycles without a plan"), std::string::npos) << r.message;
}

TEST_F(DriveTest, AConfigWithoutADriveSectionIsAClearError) {
  const fs::path file = root_ / "nodrive.yaml";
  std::ofstream(file) << "name: x\ndriver: {plugin: sim}\nfields: {IOr: {plugin: initial}}\n"
                         "planners: {Bez: {plugin: field_bezier}}\nablation: all\n";
  auto e = config::loadExperiment(file, host_);
  ASSERT_TRUE(e.hasValue()) << e.status().message();
  auto s = run(e.value(), "x");
  ASSERT_FALSE(s.hasValue());
  EXPECT_NE(s.status().message().find("no drive: section"), std::string::npos);
}

}  // namespace
}  // namespace orfield::pipeline
