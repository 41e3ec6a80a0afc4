// The ablation runner end to end on a small simulated town: rows per frame and pair, resuming a
// killed run without lost or duplicated rows, shards merged back into the single run, and the
// bad inputs (no ground truth, a failing pair, unknown --only names).
#include "orfield/pipeline/runners/ablation.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

#include "experiment_run_fixture.hpp"
#include "orfield/io/kitti_scan.hpp"
#include "orfield/io/kitti_sequence.hpp"
#include "orfield/pipeline/records/folder_lock.hpp"
#include "orfield/pipeline/records/result_record.hpp"
#include "orfield/pipeline/reports/summary.hpp"
#include "orfield/pipeline/runners/merge.hpp"

namespace orfield::pipeline {
namespace {

namespace fs = std::filesystem;
using test::readLines;

// results.csv without the timing and message columns (times differ between runs).
std::vector<std::string> resultColumns(const fs::path& dir) {
  std::vector<std::string> out;
  for (const std::string& l : readLines(dir / "results.csv")) {
    std::stringstream ss(l);
    std::string cell, kept;
    for (int c = 0; c < 14 && std::getline(ss, cell, ','); ++c) kept += cell + ",";
    out.push_back(kept);
  }
  return out;
}

class AblationTest : public test::ExperimentRunTest {
 protected:
  AblationTest() : ExperimentRunTest("ablation") {}

  config::Experiment load(const std::string& text) {
    return loadExperimentText(text, "experiment.yaml");
  }

  core::Expected<AblationSummary> run(const config::Experiment& e, const std::string& out,
                                      AblationOptions options = {}) {
    options.out_dir = root_ / out;
    options.progress = false;
    fs::create_directories(options.out_dir);
    return runAblation(e, host_, options, logger_);
  }

  static constexpr const char* kSmall =
      "name: small\nseed: 3\n"
      "driver: {plugin: sim, seed: 5, frames: 8}\n"
      "observation: {free_space: labels}\n"
      "fields:\n  Ne: {plugin: nearest}\n  IOr: {plugin: initial}\n"
      "planners:\n  Bez: {plugin: field_bezier}\n  RRT: {plugin: field_rrt_star, iterations: 200}\n"
      "ablation: [[Ne, Bez], [IOr, Bez], [IOr, RRT]]\n";
};

TEST(FrameSelectionTest, ParsesRangesAndRejectsBadText) {
  auto s = FrameSelection::parse("10:40:10");
  ASSERT_TRUE(s.hasValue());
  EXPECT_TRUE(s->contains(10));
  EXPECT_TRUE(s->contains(30));
  EXPECT_FALSE(s->contains(40));
  EXPECT_FALSE(s->contains(15));
  EXPECT_FALSE(s->contains(0));
  auto every5 = FrameSelection::parse("::5");
  ASSERT_TRUE(every5.hasValue());
  EXPECT_TRUE(every5->contains(100000));
  EXPECT_FALSE(every5->contains(3));
  auto first6 = FrameSelection::parse("6");  // N = the first N frames, as simulate --frames N
  ASSERT_TRUE(first6.hasValue());
  EXPECT_TRUE(first6->contains(0));
  EXPECT_TRUE(first6->contains(5));
  EXPECT_FALSE(first6->contains(6));
  for (const char* bad : {"a:b", "5:5", "0:10:0", "1:2:3:4", "-1:", "0", "-3", "x"}) {
    auto r = FrameSelection::parse(bad);
    ASSERT_FALSE(r.hasValue()) << bad;
    EXPECT_NE(r.status().message().find(bad), std::string::npos) << r.status().message();
  }
}

TEST(ShardTest, ParsesIndexOfCount) {
  auto s = Shard::parse("1/4");
  ASSERT_TRUE(s.hasValue());
  EXPECT_EQ(s->index, 1);
  EXPECT_EQ(s->count, 4);
  EXPECT_FALSE(Shard::parse("4/4").hasValue());
  EXPECT_FALSE(Shard::parse("x").hasValue());
  EXPECT_FALSE(Shard::parse("0/0").hasValue());
}

TEST(ShardedFramesTest, TakesEveryNthSelectedFrameAndCountsThem) {
  auto frames = FrameSelection::parse("2:12:2");  // 2 4 6 8 10
  ASSERT_TRUE(frames.hasValue());
  ShardedFrames shard1(frames.value(), Shard{1, 2});
  std::vector<std::int64_t> taken;
  for (std::int64_t i = 0; i < 20; ++i) {
    if (shard1.take(i)) taken.push_back(i);
  }
  EXPECT_EQ(taken, (std::vector<std::int64_t>{4, 8}));
  EXPECT_EQ(shard1.expectedCount(20), 2);
  EXPECT_EQ(ShardedFrames(frames.value(), Shard{0, 2}).expectedCount(20), 3);
  EXPECT_EQ(ShardedFrames(frames.value(), Shard{0, 2}).expectedCount(-1), -1);
}

TEST(FolderLockTest, ASecondHolderIsRefusedNamingTheFirstAndTheLockEndsWithItsHolder) {
  const fs::path dir =
      fs::path(::testing::TempDir()) / ("orfield_lock_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  {
    auto first = FolderLock::acquire(dir);
    ASSERT_TRUE(first.hasValue()) << first.status().message();
    auto second = FolderLock::acquire(dir);
    ASSERT_FALSE(second.hasValue());
    EXPECT_EQ(second.status().code(), core::StatusCode::kFailedPrecondition);
    EXPECT_NE(second.status().message().find("pid " + std::to_string(::getpid())),
              std::string::npos)
        << second.status().message();
    EXPECT_NE(second.status().message().find(dir.string()), std::string::npos);
  }
  EXPECT_TRUE(FolderLock::acquire(dir).hasValue());
  fs::remove_all(dir);
}

TEST(ResultRecordTest, JsonRoundTripKeepsEveryField) {
  ResultRecord r;
  r.sequence = "08";
  r.frame = 12;
  r.pair = 2;
  r.field = "Di.'";
  r.planner = "RRT";
  r.category = "turn_left";
  r.status = "exact_solution";
  r.message = "note, with \"quotes\"";
  r.paper[0] = {true, "", 0.5, 1.25, 1.0, 0.75};
  r.arc_length[1].skip_reason = "ground truth 6.1 m is shorter than R = 20 m";
  r.times.plan_ms = 2.5;
  r.ego_in_map = {1.0, 2.0, 0.5};
  r.path.points = {{0, 0}, {1.5, 0.25}};
  auto back = fromJsonLine(toJsonLine(r));
  ASSERT_TRUE(back.hasValue()) << back.status().message();
  EXPECT_EQ(back->field, "Di.'");
  EXPECT_EQ(back->message, r.message);
  EXPECT_TRUE(back->paper[0].evaluated);
  EXPECT_DOUBLE_EQ(back->paper[0].fde_m, 1.25);
  EXPECT_FALSE(back->arc_length[1].evaluated);
  EXPECT_EQ(back->arc_length[1].skip_reason, r.arc_length[1].skip_reason);
  EXPECT_DOUBLE_EQ(back->times.plan_ms, 2.5);
  ASSERT_EQ(back->path.size(), 2u);
  EXPECT_DOUBLE_EQ(back->path.points[1].y(), 0.25);
  EXPECT_FALSE(fromJsonLine("{\"sequence\": \"08\", \"fra").hasValue());
}

// Issue 16 item 3: NaN went to metrics.jsonl as null, the line did not parse back and the row
// vanished at the final rewrite ("rows: 0", exit 0).
TEST(ResultRecordTest, NonFiniteValuesAreWrittenAsNullReadBackAsNaNAndCountedInTheSummary) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  ResultRecord r;
  r.sequence = "08";
  r.field = "Ne";
  r.planner = "Bez";
  r.category = "straight";
  r.status = "exact_solution";
  r.paper[0] = {true, "", nan, std::numeric_limits<double>::infinity(), 1.0, 0.5};
  r.paper[1] = {true, "", 0.5, 1.0, 1.0, 0.5};
  r.ego_in_map = {nan, 2.0, 0.5};
  r.path.points = {{0, 0}, {nan, 0.25}};
  const std::string line = toJsonLine(r);
  EXPECT_NE(line.find("\"ade\":null"), std::string::npos) << line;
  auto back = fromJsonLine(line);
  ASSERT_TRUE(back.hasValue()) << back.status().message();
  EXPECT_TRUE(back->paper[0].evaluated);
  EXPECT_TRUE(std::isnan(back->paper[0].ade_m));
  EXPECT_TRUE(std::isnan(back->paper[0].fde_m));  // inf is null too
  EXPECT_TRUE(std::isnan(back->ego_in_map.x));
  EXPECT_TRUE(std::isnan(back->path.points[1].x()));
  EXPECT_TRUE(back->hasNonFiniteMetric());
  EXPECT_FALSE(back->failed());

  const fs::path dir =
      fs::path(::testing::TempDir()) / ("orfield_nonfinite_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "metrics.jsonl") << line << "\n";
  auto read = readRecords(dir / "metrics.jsonl");
  ASSERT_TRUE(read.hasValue());
  EXPECT_EQ(read->records.size(), 1u);
  EXPECT_EQ(read->dropped_lines, 0);
  RunInfo info;
  info.name = "nonfinite";
  info.pairs = {{"Ne", "Bez"}};
  ASSERT_TRUE(writeSummaries(dir, read->records, info).isOk());
  std::ifstream md(dir / "summary.md");
  const std::string text((std::istreambuf_iterator<char>(md)), {});
  EXPECT_NE(text.find("Rows with a NaN or inf metric (left out of the means): 1"),
            std::string::npos)
      << text;
  fs::remove_all(dir);
}

TEST(ResultRecordTest, CsvHasTheDocumentedColumnsInOrder) {
  EXPECT_EQ(csvHeader().rfind("sequence,frame,field,planner,category,status,ade_10m,fde_10m,"
                              "hitrate_10m,coverage_10m,ade_20m,fde_20m,hitrate_20m,coverage_20m,",
                              0),
            0u);
}

TEST_F(AblationTest, WritesOneRowPerFrameAndPairAndTheSummaries) {
  const config::Experiment e = load(kSmall);
  auto s = run(e, "single");
  ASSERT_TRUE(s.hasValue()) << s.status().message();
  EXPECT_EQ(s->frames_evaluated, 8);
  EXPECT_EQ(s->rows, 24);
  EXPECT_EQ(s->failed_rows, 0);
  const auto csv = readLines(root_ / "single" / "results.csv");
  ASSERT_EQ(csv.size(), 25u);
  EXPECT_EQ(csv[1].rfind("00,0,Ne,Bez,", 0), 0u) << csv[1];
  for (const char* f : {"summary.md", "summary.tex", "timing.md", "metrics.jsonl", "run.json",
                        "config.yaml", "viz/fused_00.png"}) {
    EXPECT_TRUE(fs::exists(root_ / "single" / f)) << f;
  }
  std::ifstream md(root_ / "single" / "summary.md");
  const std::string text((std::istreambuf_iterator<char>(md)), {});
  EXPECT_NE(text.find("| sequence | Ne/Bez | IOr/Bez | IOr/RRT |"), std::string::npos) << text;
  EXPECT_NE(text.find("## Fused trajectories"), std::string::npos);
}

TEST_F(AblationTest, AKilledRunResumesWithoutLostOrDuplicatedRows) {
  const config::Experiment e = load(kSmall);
  ASSERT_TRUE(run(e, "single").hasValue());
  // A run killed inside frame 5: frames 0-4 complete, two rows of frame 5, half a line.
  fs::create_directories(root_ / "killed");
  const auto all = readLines(root_ / "single" / "metrics.jsonl");
  ASSERT_EQ(all.size(), 24u);
  {
    std::ofstream out(root_ / "killed" / "metrics.jsonl");
    for (int i = 0; i < 17; ++i) out << all[i] << "\n";
    out << all[17].substr(0, all[17].size() / 2);
  }
  auto s = run(e, "killed");
  ASSERT_TRUE(s.hasValue()) << s.status().message();
  EXPECT_EQ(s->frames_resumed, 5);
  EXPECT_EQ(s->frames_evaluated, 3);
  EXPECT_EQ(s->dropped_partial_lines, 1);
  EXPECT_EQ(s->rows, 24);
  EXPECT_EQ(resultColumns(root_ / "killed"), resultColumns(root_ / "single"));
}

TEST_F(AblationTest, ASecondWriterOfTheSameRunFolderIsRefused) {
  const config::Experiment e = load(kSmall);
  fs::create_directories(root_ / "busy");
  auto holder = FolderLock::acquire(root_ / "busy");  // another `ablate` on the same --out
  ASSERT_TRUE(holder.hasValue());
  auto s = run(e, "busy");
  ASSERT_FALSE(s.hasValue());
  EXPECT_NE(s.status().message().find("is being written by pid"), std::string::npos)
      << s.status().message();
  EXPECT_FALSE(fs::exists(root_ / "busy" / "metrics.jsonl"));
}

TEST_F(AblationTest, ShardsMergeIntoTheSingleRun) {
  const config::Experiment e = load(kSmall);
  ASSERT_TRUE(run(e, "single").hasValue());
  for (int i = 0; i < 3; ++i) {
    AblationOptions o;
    o.shard = {i, 3};
    auto s = run(e, "shard" + std::to_string(i), o);
    ASSERT_TRUE(s.hasValue()) << s.status().message();
    EXPECT_GT(s->rows, 0);
    EXPECT_LT(s->rows, 24);
  }
  fs::create_directories(root_ / "merged");
  auto m =
      mergeRuns({root_ / "shard0", root_ / "shard1", root_ / "shard2"}, root_ / "merged", logger_);
  ASSERT_TRUE(m.hasValue()) << m.status().message();
  EXPECT_EQ(m->rows, 24u);
  EXPECT_EQ(m->duplicates, 0u);
  EXPECT_EQ(resultColumns(root_ / "merged"), resultColumns(root_ / "single"));
  EXPECT_TRUE(fs::exists(root_ / "merged" / "summary.md"));
  // Every shard merged: the folder records the single run's selection, so re-running its
  // config.yaml with the recorded flags reproduces it.
  auto merged = readRunInfo(root_ / "merged");
  ASSERT_TRUE(merged.hasValue()) << merged.status().message();
  EXPECT_EQ(merged->provenance.selection.shard, "0/1");
  EXPECT_EQ(merged->provenance.selection, readRunInfo(root_ / "single")->provenance.selection);
  // Two of three: recorded as such, and the missing shard is named.
  fs::create_directories(root_ / "partial");
  ASSERT_TRUE(mergeRuns({root_ / "shard2", root_ / "shard0"}, root_ / "partial", logger_));
  EXPECT_EQ(readRunInfo(root_ / "partial")->provenance.selection.shard, "0,2/3");
}

TEST(MergeSelections, ShardsOfOneSelectionAreTheWholeRunOrNameWhatIsMissing) {
  const auto shard = [](const std::string& s) {
    RunSelection r;
    r.frames = "0:8:1";
    r.only = {"Bez"};
    r.shard = s;
    return r;
  };
  std::string missing;
  EXPECT_EQ(mergeSelections({shard("1/3"), shard("0/3"), shard("2/3")}, &missing).shard, "0/1");
  EXPECT_EQ(missing, "");
  EXPECT_EQ(mergeSelections({shard("0/4"), shard("3/4")}, &missing).shard, "0,3/4");
  EXPECT_EQ(missing, "shard 1, 2 of 4 not merged");
  RunSelection other = shard("1/3");
  other.frames = "0:4:1";
  const RunSelection kept = mergeSelections({shard("0/3"), other}, &missing);
  EXPECT_EQ(kept, shard("0/3"));
  EXPECT_NE(missing.find("different selections"), std::string::npos) << missing;
  EXPECT_EQ(mergeSelections({shard("0/1")}).shard, "0/1");
}

TEST_F(AblationTest, MergeRefusesFoldersOfDifferentAblations) {
  const config::Experiment a = load(kSmall);
  AblationOptions o;
  o.frames = FrameSelection::parse("0:2").value();
  ASSERT_TRUE(run(a, "a", o).hasValue());
  o.only = {"Bez"};
  ASSERT_TRUE(run(a, "b", o).hasValue());
  fs::create_directories(root_ / "merged");
  auto m = mergeRuns({root_ / "a", root_ / "b"}, root_ / "merged", logger_);
  ASSERT_FALSE(m.hasValue());
  EXPECT_NE(m.status().message().find("different ablation"), std::string::npos);
}

TEST_F(AblationTest, ADriverWithoutGroundTruthIsAClearErrorWhenMetricsAreAsked) {
  std::string text = kSmall;
  text.replace(text.find("frames: 8}"), 10, "frames: 3, ground_truth: false}");
  const config::Experiment e = load(text);
  auto s = run(e, "nogt");
  ASSERT_FALSE(s.hasValue());
  EXPECT_NE(s.status().message().find("no ground truth"), std::string::npos)
      << s.status().message();
  EXPECT_NE(s.status().message().find("evaluation: {metrics: none}"), std::string::npos);
  const config::Experiment none = load(text + "evaluation: {metrics: none}\n");
  auto ok = run(none, "none");
  ASSERT_TRUE(ok.hasValue()) << ok.status().message();
  EXPECT_EQ(ok->rows, 9);
}

TEST_F(AblationTest, AFailingPairIsARowMarkedPlanFailedAndTheRunGoesOn) {
  // Field-Bezier needs a field: with `none` every call fails with a Status.
  std::string text = kSmall;
  text.replace(text.find("ablation:"), std::string::npos, "ablation: [[none, Bez], [IOr, Bez]]\n");
  const config::Experiment e = load(text);
  auto s = run(e, "failing");
  ASSERT_TRUE(s.hasValue()) << s.status().message();
  EXPECT_EQ(s->rows, 16);
  EXPECT_EQ(s->failed_rows, 8);
  const auto csv = readLines(root_ / "failing" / "results.csv");
  EXPECT_NE(csv[1].find(",none,Bez,"), std::string::npos);
  EXPECT_NE(csv[1].find(",plan_failed,"), std::string::npos) << csv[1];  // "failed" before issue 27
  std::ifstream md(root_ / "failing" / "summary.md");
  const std::string text_md((std::istreambuf_iterator<char>(md)), {});
  EXPECT_NE(text_md.find("Failed rows (a plugin or the driver returned an error; no metrics): 8"),
            std::string::npos);
}

// Issue 16 item 5: only the pair ids were compared, so a changed config mixed its rows with the
// old ones. Now run.json holds a hash per pair and part; a change that alters rows is refused
// naming the pair and the part, one that does not (pictures, key order) resumes.
TEST_F(AblationTest, ResumingWithAChangedConfigIsRefusedNamingWhatChanged) {
  AblationOptions first;
  first.frames = FrameSelection::parse("0:3").value();
  ASSERT_TRUE(run(load(kSmall), "out", first).hasValue());
  const auto rows_before = readLines(root_ / "out" / "metrics.jsonl");
  ASSERT_EQ(rows_before.size(), 9u);
  auto changed = [&](const std::string& from, const std::string& to) {
    std::string text = kSmall;
    text.replace(text.find(from), from.size(), to);
    return run(load(text), "out");
  };
  struct Case {
    const char* from;
    const char* to;
    const char* expected;
  };
  for (const Case& c :
       {Case{"iterations: 200", "iterations: 300", "pair 2 (IOr/RRT): planner 'RRT'"},
        Case{"seed: 3\n", "seed: 4\n", "pair 0 (Ne/Bez): seed"},
        Case{"{free_space: labels}", "{free_space: geometric}",
             "pair 0 (Ne/Bez): observation: settings"},
        Case{"ablation:", "evaluation: {time_budget_ms: 50}\nablation:",
             "pair 0 (Ne/Bez): evaluation: settings"},
        Case{"IOr: {plugin: initial}", "IOr: {plugin: nearest}",
             "pair 1 (IOr/Bez): field 'IOr'"}}) {
    auto s = changed(c.from, c.to);
    ASSERT_FALSE(s.hasValue()) << c.to;
    EXPECT_NE(s.status().message().find(c.expected), std::string::npos) << s.status().message();
    EXPECT_NE(s.status().message().find("run.json"), std::string::npos) << s.status().message();
    EXPECT_EQ(readLines(root_ / "out" / "metrics.jsonl"), rows_before) << "nothing rewritten";
  }
  // Pictures and key order do not change rows: the run resumes.
  auto s = changed("RRT: {plugin: field_rrt_star, iterations: 200}",
                   "RRT: {iterations: 200, plugin: field_rrt_star}\nevaluation: {viz_every: 0}");
  ASSERT_TRUE(s.hasValue()) << s.status().message();
  EXPECT_EQ(s->frames_resumed, 3);
  EXPECT_EQ(s->rows, 24);
}

// Issue 16 item 4: one unreadable scan stopped the run after ten retries of the same frame,
// with no summary. Now it costs its own rows (read_failed) and the run goes on.
TEST_F(AblationTest, AnUnreadableScanCostsOnlyItsFrameAndIsCounted) {
  test::writeKittiWithBadScan(root_, 6, 2);
  const config::Experiment e = load(
      "name: bad_scan\n"
      "driver: {plugin: replay, root: kitti, sequence: \"05\", future_length_m: 20}\n"
      "fields:\n  Ne: {plugin: nearest}\n  IOr: {plugin: initial}\n"
      "planners:\n  Bez: {plugin: field_bezier}\n"
      "ablation: [[Ne, Bez], [IOr, Bez]]\n");
  auto s = run(e, "bad");
  ASSERT_TRUE(s.hasValue()) << s.status().message();
  EXPECT_EQ(s->rows, 12);
  EXPECT_EQ(s->frames_evaluated, 5);
  EXPECT_EQ(s->frames_read_failed, 1);
  EXPECT_EQ(s->read_failed_rows, 2);
  EXPECT_EQ(s->driver_errors, 1);
  auto read = readRecords(root_ / "bad" / "metrics.jsonl");
  ASSERT_TRUE(read.hasValue());
  for (const ResultRecord& r : read->records) {
    EXPECT_EQ(r.status == "read_failed", r.frame == 2) << r.frame << " " << r.status;
    if (r.frame == 2) {
      EXPECT_NE(r.message.find("000002.bin"), std::string::npos) << r.message;
    }
  }
  std::ifstream md(root_ / "bad" / "summary.md");
  const std::string text((std::istreambuf_iterator<char>(md)), {});
  EXPECT_NE(text.find("2 rows have status read_failed"), std::string::npos) << text;
  // Resuming keeps the frame's rows (complete) and reads nothing again.
  auto again = run(e, "bad");
  ASSERT_TRUE(again.hasValue()) << again.status().message();
  EXPECT_EQ(again->frames_resumed, 6);
  EXPECT_EQ(again->read_failed_rows, 2);
}

TEST_F(AblationTest, OnlyNamesThatMatchNothingAreRejected) {
  const config::Experiment e = load(kSmall);
  auto pairs = selectPairs(e, {"IOr"});
  ASSERT_TRUE(pairs.hasValue());
  EXPECT_EQ(pairs->size(), 2u);
  auto method = selectPairs(e, {"IOr/RRT"});
  ASSERT_TRUE(method.hasValue());
  EXPECT_EQ(method->size(), 1u);
  auto bad = selectPairs(e, {"Gr"});
  ASSERT_FALSE(bad.hasValue());
  EXPECT_NE(bad.status().message().find("'Gr'"), std::string::npos);
  EXPECT_NE(bad.status().message().find("Ne/Bez"), std::string::npos);
}

// The runner hands each pair its own PlanRequest::state across the frames of a sequence: Se.
// (segmentation, temporal window 2.1 s) sees one more past choice per evaluated frame, and with a
// frame stride only the choices of the evaluated frames.
TEST_F(AblationTest, EachPairKeepsItsPlannerStateAcrossTheFramesOfASequence) {
  const config::Experiment e = load(
      "name: state\nseed: 3\n"
      "driver: {plugin: sim, seed: 5, frames: 6, ground_truth: true}\n"
      "observation: {free_space: labels}\n"
      "planners:\n  Se: {plugin: segmentation}\n  Se2: {plugin: segmentation}\n"
      "ablation: [[none, Se], [none, Se2]]\n");
  auto history = [](const ResultRecord& r) {
    const std::size_t at = r.message.find("history ");
    return at == std::string::npos ? -1 : std::stoi(r.message.substr(at + 8));
  };
  auto dense = run(e, "dense");
  ASSERT_TRUE(dense.hasValue()) << dense.status().message();
  auto rows = readRecords(root_ / "dense" / "metrics.jsonl");
  ASSERT_TRUE(rows.hasValue()) << rows.status().message();
  ASSERT_EQ(rows->records.size(), 12u);
  for (const ResultRecord& r : rows->records) {
    EXPECT_EQ(history(r), r.frame) << r.planner << " frame " << r.frame << ": " << r.message;
  }
  AblationOptions strided;
  strided.frames = FrameSelection::parse("0:6:2").value();  // 0.2 s apart
  auto sparse = run(e, "strided", strided);
  ASSERT_TRUE(sparse.hasValue()) << sparse.status().message();
  rows = readRecords(root_ / "strided" / "metrics.jsonl");
  ASSERT_TRUE(rows.hasValue()) << rows.status().message();
  ASSERT_EQ(rows->records.size(), 6u);
  for (const ResultRecord& r : rows->records) {
    EXPECT_EQ(history(r), r.frame / 2) << r.planner << " frame " << r.frame << ": " << r.message;
  }
}

// A replay sequence 05 of 12 poses driving 11 m along +x with `route` as its guidance.
void writeRouteSequence(const fs::path& root, const core::Path& route) {
  const fs::path seq = root / "kitti" / "sequences" / "05";
  fs::create_directories(seq / "velodyne");
  const io::KittiCalib calib = io::kittiOdometryCalib();
  std::vector<core::Pose3> lidar;
  for (int i = 0; i < 12; ++i) {
    core::Pose3 p = core::Pose3::Identity();
    p.translation() << 1.0 * i, 0.0, 0.0;
    lidar.push_back(p);
  }
  std::ofstream(seq / "calib.txt") << io::formatCalib(calib);
  std::ofstream(seq / "poses.txt") << io::formatPoses(io::lidarToCameraPoses(lidar, calib.tr));
  std::ofstream(seq / "guidance_osm.txt") << io::formatGuidance(route);
  core::PointCloud cloud;
  cloud.points = {{5.f, 0.f, -1.7f, 0.2f}};
  for (int i = 0; i < 12; ++i) {
    char name[32];
    std::snprintf(name, sizeof(name), "%06d.bin", i);
    std::ofstream(seq / "velodyne" / name, std::ios::binary) << io::encodeVelodyneBin(cloud);
  }
}

std::string routeExperiment(const char* alignment) {
  return std::string(
             "name: route_check\n"
             "driver: {plugin: replay, root: kitti, sequence: \"05\", "
             "future_length_m: 5}\n"
             "observation: {route_alignment: ") +
         alignment +
         "}\n"
         "fields:\n  IOr: {plugin: initial}\n"
         "planners:\n  Bez: {plugin: field_bezier}\n"
         "ablation: [[IOr, Bez]]\n";
}

core::Path straightRoute(double from_x, double to_x, Eigen::Vector2d offset) {
  core::Path route;
  for (double x = from_x; from_x < to_x ? x <= to_x : x >= to_x; x += from_x < to_x ? 0.5 : -0.5)
    route.points.push_back(Eigen::Vector2d(x, 0.0) + offset);
  return route;
}

// Issue 16 item 8: a route translated 5 km away was aligned by DTW and scored as if it were the
// real one. Now the DTW pre-pass refuses it naming the distance; under causal localisation (no
// match, every row fails) the run warns naming it, in the log and run.json.
TEST_F(AblationTest, ARouteFarFromTheTrajectoryIsRefusedUnderDtwAndWarnedAboutUnderCausal) {
  writeRouteSequence(root_, straightRoute(-5.0, 60.0, {3000.0, 4000.0}));
  auto dtw = run(load(routeExperiment("dtw")), "dtw");
  ASSERT_FALSE(dtw.hasValue());
  const std::string& m = dtw.status().message();
  EXPECT_NE(m.find("route alignment (dtw), sequence 05: the route lies a median 49"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("more than 50 m"), std::string::npos) << m;
  auto causal = run(load(routeExperiment("causal")), "causal");
  ASSERT_TRUE(causal.hasValue()) << causal.status().message();
  ASSERT_EQ(causal->route_warnings.size(), 1u);
  EXPECT_NE(causal->route_warnings[0].find("sequence 05: the route lies a median 49"),
            std::string::npos)
      << causal->route_warnings[0];
  std::ifstream json(root_ / "causal" / "run.json");
  const std::string text((std::istreambuf_iterator<char>(json)), {});
  EXPECT_NE(text.find("the route lies a median 49"), std::string::npos) << text;
}

// A reversed route (DTW aligns it and the rows are scored) is warned about naming the cosine; the
// real route is not.
TEST_F(AblationTest, AReversedRouteIsWarnedAboutAndTheRealOneIsNot) {
  writeRouteSequence(root_, straightRoute(60.0, -5.0, {0.0, 0.0}));
  auto reversed = run(load(routeExperiment("dtw")), "reversed");
  ASSERT_TRUE(reversed.hasValue()) << reversed.status().message();
  ASSERT_EQ(reversed->route_warnings.size(), 1u);
  EXPECT_NE(reversed->route_warnings[0].find(
                "sequence 05: the route runs against the driving direction (mean cosine -1.00"),
            std::string::npos)
      << reversed->route_warnings[0];
  fs::remove_all(root_ / "kitti");
  writeRouteSequence(root_, straightRoute(-5.0, 60.0, {0.0, 0.0}));
  auto real = run(load(routeExperiment("dtw")), "real");
  ASSERT_TRUE(real.hasValue()) << real.status().message();
  EXPECT_TRUE(real->route_warnings.empty()) << real->route_warnings[0];
  EXPECT_EQ(real->rows, 12);
}

}  // namespace
}  // namespace orfield::pipeline
