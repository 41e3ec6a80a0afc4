// The serve loop against a scripted driver and a fake compute (no plugins): a path per scan; a
// planner slower than the deadline gets the last good path re-sent once (moved into the newest
// frame) and then a stop, while it still runs; a failed cycle after a re-send stops; a driver
// timeout stops and serve goes on; the end of the data ends it; repeated driver errors end it
// with the reason; a stop request ends it with a final stop; index gaps are dropped scans.
// Deadlines are generous next to the fake work (a fast cycle does nothing, a slow one sleeps
// 1.5 s against a 100 ms deadline), so a busy machine cannot change the outcome.
#include "orfield/pipeline/runners/serve_loop.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <map>
#include <set>
#include <thread>
#include <vector>

#include "orfield/log/logging.hpp"

namespace orfield::pipeline {
namespace {

// One next() of the script: a frame (index, ego x in the map [m]) or a status.
struct Step {
  std::int64_t index = 0;
  double x_m = 0.0;
  core::Status status;
};
Step frameStep(std::int64_t index, double x_m = 0.0) { return {index, x_m, core::Status::ok()}; }
Step statusStep(core::Status s) { return {-1, 0.0, std::move(s)}; }

struct Published {
  std::int64_t frame_index;
  bool has_observation, late;
  std::int64_t path_points;
  std::string stop_reason, last_error;
};

class ScriptedDriver : public plugin::Driver {
 public:
  explicit ScriptedDriver(std::vector<Step> script) : script_(std::move(script)) {}
  core::Status configure(const plugin::PluginContext&) override { return core::Status::ok(); }
  core::Status next(core::Frame* frame) override {
    if (on_next_) on_next_(next_);
    if (next_ >= script_.size()) return {core::StatusCode::kEndOfData, "script done"};
    const Step& s = script_[next_++];
    if (!s.status.isOk()) return s.status;
    frame->sequence = "s";
    frame->index = s.index;
    frame->stamp_s = 0.1 * static_cast<double>(s.index);
    frame->pose = core::Pose3::Identity();
    frame->pose.translation().x() = s.x_m;
    return core::Status::ok();
  }
  core::Status command(const core::Trajectory& t) override {
    commands.push_back(t);
    return core::Status::ok();
  }
  core::Status publish(const plugin::CycleReport& r) override {
    published.push_back({r.frame_index, r.observation != nullptr, r.late,
                         r.path ? static_cast<std::int64_t>(r.path->poses.size()) : -1,
                         r.stop_reason, r.last_error});
    return core::Status::ok();
  }

  std::vector<core::Trajectory> commands;
  std::vector<Published> published;
  std::function<void(std::size_t)> on_next_;  // called with the step about to be read

 private:
  std::vector<Step> script_;
  std::size_t next_ = 0;
};

// A compute that plans the straight path (0,0)-(1,0)-(2,0); frames in `slow` sleep 1.5 s first,
// frames in `fail` fail.
struct FakeCompute {
  std::set<std::int64_t> slow, fail;
  std::function<void()> on_compute;
  CycleOutput operator()(const std::shared_ptr<const core::Frame>& frame) const {
    if (on_compute) on_compute();
    if (slow.count(frame->index)) std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    CycleOutput out;
    out.observation = core::Observation{};
    if (fail.count(frame->index)) {
      out.status = core::internalError("planner P: no feasible path");
      return out;
    }
    out.path.points = {{0.0, 0.0}, {1.0, 0.0}, {2.0, 0.0}};
    return out;
  }
};

struct ServeRun {
  ServeSummary summary;
  std::vector<ServeCycleRecord> records;
};

ServeRun serve(ScriptedDriver& driver, FakeCompute compute, ServeLoopParams params = {}) {
  ServeRun run;
  ServeLoop loop(
      driver, compute, params, "F/P",
      [&run](const ServeCycleRecord& r) { run.records.push_back(r); },
      log::makeLogger("test", spdlog::level::off));
  run.summary = loop.run();
  return run;
}

std::vector<std::string> outcomes(const ServeRun& run) {
  std::vector<std::string> out;
  for (const ServeCycleRecord& r : run.records) out.push_back(r.outcome + ":" + r.sent);
  return out;
}

TEST(ServeLoopTest, EveryScanGetsItsPathAndTheEndOfDataEndsWithAFinalStop) {
  ScriptedDriver driver({frameStep(0), frameStep(1), frameStep(2)});
  const ServeRun run = serve(driver, FakeCompute{});
  EXPECT_EQ(outcomes(run),
            (std::vector<std::string>{"path:path", "path:path", "path:path", "end:stop"}));
  ASSERT_EQ(driver.commands.size(), 4u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(driver.commands[k].poses.size(), 3u);
    ASSERT_EQ(driver.commands[k].stamps_s.size(), 3u);
    EXPECT_GE(driver.commands[k].stamps_s.front(), 0.1 * k);  // the frame's stamp + latency
  }
  EXPECT_TRUE(driver.commands.back().empty());
  ASSERT_EQ(driver.published.size(), 4u);
  EXPECT_TRUE(driver.published[0].has_observation);
  EXPECT_EQ(driver.published[0].path_points, 3);
  EXPECT_EQ(run.summary.end, ServeEnd::kEndOfData);
  EXPECT_NE(run.summary.end_reason.find("script done"), std::string::npos);
  EXPECT_EQ(run.summary.paths, 3);
  EXPECT_EQ(run.summary.frames, 3);
  EXPECT_EQ(run.summary.late + run.summary.stalled + run.summary.failed, 0);
  EXPECT_GT(run.summary.max_ms, 0.0);
}

TEST(ServeLoopTest, APlannerPastTheDeadlineGetsTheLastGoodPathOnceThenAStopWhileItRuns) {
  // The car moves 1 m forward per frame: the re-sent path is the last good one seen from there.
  ScriptedDriver driver({frameStep(0, 0.0), frameStep(1, 1.0), frameStep(2, 2.0)});
  FakeCompute compute;
  compute.slow = {1};
  ServeLoopParams params;
  params.deadline_ms = 100.0;
  const ServeRun run = serve(driver, compute, params);
  EXPECT_EQ(outcomes(run), (std::vector<std::string>{"path:path", "stalled:resend+stop",
                                                     "path:path", "end:stop"}));
  ASSERT_EQ(driver.commands.size(), 5u);
  const core::Trajectory& resent = driver.commands[1];
  ASSERT_EQ(resent.poses.size(), 3u);
  EXPECT_NEAR(resent.poses[0].x, -1.0, 1e-9);
  EXPECT_NEAR(resent.poses[2].x, 1.0, 1e-9);
  EXPECT_TRUE(driver.commands[2].empty());  // the stop, sent before the planner returned
  const ServeCycleRecord& stalled = run.records[1];
  EXPECT_NE(stalled.stop_reason.find("still running"), std::string::npos) << stalled.stop_reason;
  EXPECT_LT(stalled.command_ms, stalled.cycle_ms);  // the re-send went out before the end
  EXPECT_GE(stalled.cycle_ms, 1400.0);              // the record waited for the planner
  ASSERT_EQ(driver.published.size(), 4u);
  EXPECT_TRUE(driver.published[1].late);
  EXPECT_FALSE(driver.published[1].has_observation);  // still the worker's then
  EXPECT_EQ(driver.commands[3].poses.size(), 3u);     // planning again
  EXPECT_EQ(run.summary.stalled, 1);
  EXPECT_EQ(run.summary.resends, 1);
  EXPECT_EQ(run.summary.stops, 2);
}

TEST(ServeLoopTest, ASecondBadCycleInARowStopsWithTheReason) {
  ScriptedDriver driver({frameStep(0), frameStep(1), frameStep(2), frameStep(3), frameStep(4)});
  FakeCompute compute;
  compute.fail = {1, 2, 3};
  const ServeRun run = serve(driver, compute);
  EXPECT_EQ(outcomes(run), (std::vector<std::string>{"path:path", "failed:resend", "failed:stop",
                                                     "failed:stop", "path:path", "end:stop"}));
  EXPECT_NE(run.records[1].error.find("no feasible path"), std::string::npos);
  EXPECT_NE(run.records[2].stop_reason.find("re-sent"), std::string::npos)
      << run.records[2].stop_reason;
  EXPECT_NE(run.records[2].stop_reason.find("no feasible path"), std::string::npos);
  EXPECT_EQ(driver.published[2].stop_reason, run.records[2].stop_reason);
  EXPECT_FALSE(driver.published[2].last_error.empty());
  EXPECT_EQ(run.summary.failed, 3);
  EXPECT_EQ(run.summary.resends, 1);
}

TEST(ServeLoopTest, ADriverTimeoutStopsAndServeWaitsForDataAgain) {
  ScriptedDriver driver({frameStep(0),
                         statusStep({core::StatusCode::kTimeout, "no scan for 0.5 s on /points"}),
                         frameStep(1)});
  const ServeRun run = serve(driver, FakeCompute{});
  EXPECT_EQ(outcomes(run),
            (std::vector<std::string>{"path:path", "timeout:stop", "path:path", "end:stop"}));
  EXPECT_EQ(run.records[1].stop_reason, "no scan for 0.5 s on /points");
  EXPECT_TRUE(driver.commands[1].empty());
  EXPECT_EQ(driver.published[1].frame_index, -1);
  EXPECT_EQ(run.summary.timeouts, 1);
  EXPECT_EQ(run.summary.end, ServeEnd::kEndOfData);
}

TEST(ServeLoopTest, DriverErrorsInARowEndServeWithTheLastErrorAfterAStop) {
  std::vector<Step> script = {frameStep(0)};
  for (int k = 0; k < 5; ++k) script.push_back(statusStep(core::parseError("malformed cloud")));
  script.push_back(frameStep(1));  // never reached
  ScriptedDriver driver(script);
  ServeLoopParams params;
  params.max_consecutive_errors = 3;
  const ServeRun run = serve(driver, FakeCompute{}, params);
  EXPECT_EQ(outcomes(run), (std::vector<std::string>{"path:path", "failed:resend", "failed:stop",
                                                     "failed:stop", "end:stop"}));
  EXPECT_EQ(run.summary.end, ServeEnd::kErrors);
  EXPECT_NE(run.summary.end_reason.find("3 driver errors in a row"), std::string::npos);
  EXPECT_NE(run.summary.end_reason.find("malformed cloud"), std::string::npos);
  EXPECT_TRUE(driver.commands.back().empty());
}

TEST(ServeLoopTest, AnErrorBetweenGoodFramesCostsOneCycleAndResetsTheCount) {
  ScriptedDriver driver({frameStep(0), statusStep(core::parseError("bad")), frameStep(1),
                         statusStep(core::parseError("bad")), frameStep(2)});
  ServeLoopParams params;
  params.max_consecutive_errors = 2;
  const ServeRun run = serve(driver, FakeCompute{}, params);
  EXPECT_EQ(run.summary.end, ServeEnd::kEndOfData);
  EXPECT_EQ(run.summary.paths, 3);
  EXPECT_EQ(run.summary.resends, 2);
}

TEST(ServeLoopTest, AStopRequestEndsWithAFinalStop) {
  std::atomic<bool> stop{false};
  ScriptedDriver driver({frameStep(0), frameStep(1), frameStep(2), frameStep(3)});
  driver.on_next_ = [&stop](std::size_t step) {
    if (step == 2) stop.store(true);  // the signal arrives while next() blocks
  };
  ServeLoopParams params;
  params.stop = &stop;
  const ServeRun run = serve(driver, FakeCompute{}, params);
  EXPECT_EQ(outcomes(run), (std::vector<std::string>{"path:path", "path:path", "end:stop"}));
  EXPECT_EQ(run.summary.end, ServeEnd::kSignal);
  EXPECT_EQ(run.records.back().stop_reason, "stopped by signal");
  EXPECT_TRUE(driver.commands.back().empty());
  EXPECT_EQ(driver.published.back().stop_reason, "stopped by signal");
}

TEST(ServeLoopTest, AStopRequestDuringASlowPlanAbandonsItsResult) {
  std::atomic<bool> stop{false};
  ScriptedDriver driver({frameStep(0), frameStep(1)});
  FakeCompute compute;
  compute.slow = {1};
  compute.on_compute = [&stop, n = std::make_shared<int>(0)] {
    if ((*n)++ == 1) stop.store(true);
  };
  ServeLoopParams params;
  params.stop = &stop;
  params.deadline_ms = 10000.0;  // the stop request, not the watchdog, ends the cycle
  const ServeRun run = serve(driver, compute, params);
  EXPECT_EQ(outcomes(run), (std::vector<std::string>{"path:path", "aborted:none", "end:stop"}));
  EXPECT_EQ(run.summary.end, ServeEnd::kSignal);
  EXPECT_EQ(driver.commands.size(), 2u);  // the slow plan never went out
}

TEST(ServeLoopTest, IndexGapsAreDroppedScansAndMaxCyclesEnds) {
  ScriptedDriver driver({frameStep(0), frameStep(3), frameStep(4), frameStep(5)});
  ServeLoopParams params;
  params.max_cycles = 3;
  const ServeRun run = serve(driver, FakeCompute{}, params);
  EXPECT_EQ(run.records[1].dropped, 2);
  EXPECT_EQ(run.summary.dropped, 2);
  EXPECT_EQ(run.summary.end, ServeEnd::kMaxCycles);
  EXPECT_EQ(run.summary.frames, 3);
}

TEST(ServeLoopTest, RecordsAreJsonLinesWithTheirFields) {
  ServeCycleRecord r;
  r.cycle = 4;
  r.frame_index = 12;
  r.outcome = "late";
  r.sent = "resend";
  r.cycle_ms = 123.4567;
  const std::string line = toJsonLine(r);
  EXPECT_EQ(line.find('\n'), std::string::npos);
  EXPECT_NE(line.find("\"outcome\":\"late\""), std::string::npos) << line;
  EXPECT_NE(line.find("\"cycle_ms\":123.457"), std::string::npos) << line;
  ServeSummary s;
  s.end = ServeEnd::kSignal;
  EXPECT_NE(toJson(s).find("\"end\": \"signal\""), std::string::npos) << toJson(s);
}

TEST(ServeLoopTest, BadParametersAreRejectedByName) {
  ServeLoopParams p;
  p.deadline_ms = 0.0;
  EXPECT_NE(p.validate().message().find("deadline_ms"), std::string::npos);
  p = {};
  p.max_consecutive_errors = 0;
  EXPECT_NE(p.validate().message().find("max_consecutive_errors"), std::string::npos);
  p = {};
  p.max_cycles = 0;
  EXPECT_NE(p.validate().message().find("max_cycles"), std::string::npos);
  EXPECT_TRUE(ServeLoopParams{}.validate().isOk());
}

}  // namespace
}  // namespace orfield::pipeline
