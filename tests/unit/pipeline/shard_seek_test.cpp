// Shards that seek, end to end through the ablation runner on both drivers: the rows of shard k
// of N equal the single run's rows of those frames (times aside), with past scans aggregated into
// the observation, the causal route localisation and the full observation of the oracles; and
// each shard reads whole only its frames and the scan history before them (so a runner that fell
// back to reading everything fails these tests).
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

#include "experiment_run_fixture.hpp"
#include "orfield/pipeline/records/result_record.hpp"
#include "orfield/pipeline/runners/ablation.hpp"
#include "orfield/sim/recorder.hpp"

namespace orfield::pipeline {
namespace {

namespace fs = std::filesystem;

class ShardSeekTest : public test::ExperimentRunTest {
 protected:
  ShardSeekTest() : ExperimentRunTest("shard_seek") {}

  config::Experiment load(const std::string& text) {
    return loadExperimentText(text, "experiment.yaml");
  }

  core::Expected<AblationSummary> run(const config::Experiment& e, const std::string& out,
                                      FrameSelection frames, Shard shard = {}) {
    AblationOptions options;
    options.frames = frames;
    options.out_dir = root_ / out;
    options.progress = false;
    options.summaries = false;
    options.shard = shard;
    fs::create_directories(options.out_dir);
    return runAblation(e, host_, options, logger_);
  }

  // The rows of a run folder by frame, each as its JSON line with the times zeroed.
  std::map<std::int64_t, std::vector<std::string>> rowsByFrame(const std::string& out) {
    auto read = readRecords(root_ / out / "metrics.jsonl");
    EXPECT_TRUE(read.hasValue()) << read.status().message();
    std::map<std::int64_t, std::vector<std::string>> rows;
    if (!read) return rows;
    for (ResultRecord r : read->records) {
      r.times = {};
      rows[r.frame].push_back(toJsonLine(r));
    }
    return rows;
  }

  // Runs every shard of `count` over `frames` and checks its rows against the single run's rows
  // of its frames, and its whole reads: its own frames and the `history` frames before each.
  void expectShardsEqualTheSingleRun(const config::Experiment& e, FrameSelection frames, int count,
                                     int history) {
    auto single = run(e, "single", frames);
    ASSERT_TRUE(single.hasValue()) << single.status().message();
    EXPECT_EQ(single->failed_rows, 0);
    const auto all = rowsByFrame("single");
    ASSERT_FALSE(all.empty());
    for (int k = 0; k < count; ++k) {
      SCOPED_TRACE("shard " + std::to_string(k) + "/" + std::to_string(count));
      const std::string out = "shard" + std::to_string(k);
      auto s = run(e, out, frames, Shard{k, count});
      ASSERT_TRUE(s.hasValue()) << s.status().message();
      std::set<std::int64_t> whole;
      std::map<std::int64_t, std::vector<std::string>> expected;
      int selected = 0;
      for (const auto& [frame, rows] : all) {
        if (selected++ % count != k) continue;
        expected[frame] = rows;
        for (std::int64_t j = std::max<std::int64_t>(0, frame - history); j <= frame; ++j)
          whole.insert(j);
      }
      EXPECT_EQ(rowsByFrame(out), expected);
      EXPECT_EQ(s->frames_read_whole, static_cast<std::int64_t>(whole.size()));
    }
  }
};

constexpr const char* kPairs =
    "fields:\n  Di: {plugin: dijkstra, observation: partial}\n"
    "  Di.': {plugin: dijkstra, observation: full}\n  IOr: {plugin: initial}\n"
    "planners:\n  Bez: {plugin: field_bezier}\n"
    "ablation: [[Di, Bez], [Di.', Bez], [IOr, Bez]]\n";

// Partial observation with one past scan (a scan history of 8 frames), the oracle's full
// observation and the causal localiser over 24 frames; frames 0, 6, 12, 18 evaluated, so a shard
// seeks past whole stretches and rebuilds the history before each of its frames.
TEST_F(ShardSeekTest, SimShardsSeekAndTheirRowsEqualTheSingleRun) {
  const config::Experiment e =
      load(std::string("name: seek_sim\nseed: 3\n") +
           "driver: {plugin: sim, seed: 5, frames: 24, full_observation_scans: 1, "
           "full_observation_step: 3}\n"
           "observation: {free_space: labels, past_scans: 1, route_alignment: causal}\n" +
           kPairs);
  expectShardsEqualTheSingleRun(e, FrameSelection{0, 24, 6}, 3, 8);
}

// A sequence written by the simulator's recorder, replayed with its full observation; no past
// scans, so each shard reads exactly its own frames.
TEST_F(ShardSeekTest, ReplayShardsSeekAndTheirRowsEqualTheSingleRun) {
  sim::SimConfig cfg;
  cfg.town.size_m = 200.0;
  cfg.town.block_m = 60.0;
  cfg.frames = 12;
  cfg.seed = 4;
  auto rec = sim::recordSequence(cfg, root_ / "data");
  ASSERT_TRUE(rec.hasValue()) << rec.status().toString();
  const config::Experiment e = load(
      "name: seek_replay\nseed: 3\n"
      "driver: {plugin: replay, root: data, sequence: '00', full_observation_frames: 2, "
      "full_observation_step: 2}\n"
      "observation: {free_space: labels, route_alignment: causal}\n" +
      std::string(kPairs));
  expectShardsEqualTheSingleRun(e, FrameSelection{}, 3, 0);
}

}  // namespace
}  // namespace orfield::pipeline
