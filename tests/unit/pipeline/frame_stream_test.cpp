// FrameStream against scripted drivers: a frame the driver names and skips costs only itself (the
// stream records it and goes on, however many there are), a driver that fails without advancing
// stops the stream after ten failures in a row (issue 16 item 4); readOne (serve's read) hands
// back every call's outcome with the same count in a row, and a driver's exception is a failure.
#include "orfield/pipeline/stages/frame_stream.hpp"

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <vector>

#include "orfield/log/logging.hpp"

namespace orfield::pipeline {
namespace {

// Frames 0..count-1 of sequence "01"; `bad` frames fail. Advancing drivers name the failed frame
// and move on; a stuck driver names it and stays (the replay driver before the fix).
class ScriptedDriver : public plugin::Driver {
 public:
  enum class OnFailure { kAdvance, kStay, kNameNothing };
  ScriptedDriver(int count, std::set<int> bad, OnFailure mode)
      : count_(count), bad_(std::move(bad)), mode_(mode) {}
  core::Status configure(const plugin::PluginContext&) override { return core::Status::ok(); }
  core::Status next(core::Frame* frame) override {
    ++calls_;
    if (next_ >= count_) return {core::StatusCode::kEndOfData, "end"};
    const int i = next_;
    if (mode_ != OnFailure::kNameNothing) {
      frame->sequence = "01";
      frame->index = i;
    }
    if (bad_.count(i)) {
      if (mode_ == OnFailure::kAdvance) ++next_;
      return core::parseError("frame " + std::to_string(i) + ": truncated scan");
    }
    frame->sequence = "01";
    frame->index = i;
    ++next_;
    return core::Status::ok();
  }
  int calls_ = 0;

 private:
  int count_;
  std::set<int> bad_;
  OnFailure mode_;
  int next_ = 0;
};

// Each next() answers the next status of `script` (kOk: frame `index` = the call's number);
// `throws` makes the call of that number throw.
class ListDriver : public plugin::Driver {
 public:
  ListDriver(std::vector<core::StatusCode> script, int throws = -1)
      : script_(std::move(script)), throws_(throws) {}
  core::Status configure(const plugin::PluginContext&) override { return core::Status::ok(); }
  core::Status next(core::Frame* frame) override {
    const int k = calls_++;
    if (k == throws_) throw std::runtime_error("socket closed");
    if (k >= static_cast<int>(script_.size())) return {core::StatusCode::kEndOfData, "end"};
    if (script_[k] != core::StatusCode::kOk) return {script_[k], "call " + std::to_string(k)};
    frame->sequence = "01";
    frame->index = k;
    return core::Status::ok();
  }

 private:
  std::vector<core::StatusCode> script_;
  int throws_;
  int calls_ = 0;
};

std::shared_ptr<spdlog::logger> quiet() { return log::makeLogger("test", spdlog::level::off); }

TEST(FrameStreamTest, AFrameTheDriverSkipsCostsOnlyItselfAndTheStreamGoesOn) {
  // 12 bad frames in a row: more than ten, but each one advances the driver.
  std::set<int> bad = {3};
  for (int i = 10; i < 22; ++i) bad.insert(i);
  ScriptedDriver driver(30, bad, ScriptedDriver::OnFailure::kAdvance);
  FrameStream stream(driver, quiet());
  std::vector<std::int64_t> delivered, failed;
  for (;;) {
    auto next = stream.next();
    ASSERT_TRUE(next.hasValue()) << next.status().message();
    for (const FrameReadFailure& f : stream.takeReadFailures()) {
      EXPECT_EQ(f.sequence, "01");
      EXPECT_NE(f.status.message().find("truncated scan"), std::string::npos);
      // Reported before the frame after it.
      EXPECT_TRUE(delivered.empty() || f.index > delivered.back());
      failed.push_back(f.index);
    }
    if (!next.value()) break;
    delivered.push_back(next.value()->index);
  }
  EXPECT_EQ(failed, std::vector<std::int64_t>(bad.begin(), bad.end()));
  EXPECT_EQ(delivered.size() + failed.size(), 30u);
  EXPECT_EQ(stream.readFailures(), 13);
  EXPECT_EQ(stream.errors(), 13);
}

TEST(FrameStreamTest, ADriverThatDoesNotAdvanceStopsTheStreamAfterTenFailuresInARow) {
  for (auto mode : {ScriptedDriver::OnFailure::kStay, ScriptedDriver::OnFailure::kNameNothing}) {
    ScriptedDriver driver(30, {2}, mode);
    FrameStream stream(driver, quiet());
    ASSERT_TRUE(stream.next().hasValue());
    ASSERT_TRUE(stream.next().hasValue());
    auto stuck = stream.next();
    ASSERT_FALSE(stuck.hasValue());
    EXPECT_NE(stuck.status().message().find("10 frames in a row"), std::string::npos)
        << stuck.status().message();
    EXPECT_NE(stuck.status().message().find("truncated scan"), std::string::npos);
    // The stuck frame named once is one read failure and the retries of the same frame count
    // toward the ten (kStay); a driver that names no frame only retries (kNameNothing).
    const int named = mode == ScriptedDriver::OnFailure::kStay ? 1 : 0;
    EXPECT_EQ(stream.readFailures(), named);
    EXPECT_EQ(driver.calls_, 2 + named + FrameStream::kMaxConsecutiveFailures);
  }
}

TEST(FrameStreamTest, ReadOneHandsBackEveryOutcomeAndCountsFailuresInARow) {
  using C = core::StatusCode;
  ListDriver driver({C::kOk, C::kParseError, C::kTimeout, C::kParseError, C::kOk, C::kParseError,
                     C::kParseError, C::kParseError, C::kOk});
  FrameStream stream(driver, quiet(), 3);
  using K = FrameStream::ReadKind;
  std::vector<K> kinds;
  std::vector<int> in_row;
  bool gave_up = false;
  for (int k = 0; k < 8 && !gave_up; ++k) {
    const FrameStream::ReadOne read = stream.readOne();
    kinds.push_back(read.kind);
    in_row.push_back(stream.failuresInRow());
    gave_up = stream.gaveUp();
    if (read.kind == K::kFailed) {
      EXPECT_EQ(read.status.message(), "call " + std::to_string(k));
    }
  }
  // A timeout is no failure (serve waits for data); a frame resets the count; the third
  // failure in a row reaches the limit of 3.
  EXPECT_EQ(kinds, (std::vector<K>{K::kFrame, K::kFailed, K::kTimeout, K::kFailed, K::kFrame,
                                   K::kFailed, K::kFailed, K::kFailed}));
  EXPECT_EQ(in_row, (std::vector<int>{0, 1, 1, 2, 0, 1, 2, 3}));
  EXPECT_TRUE(gave_up);
  EXPECT_EQ(stream.maxFailuresInRow(), 3);
}

TEST(FrameStreamTest, ReadOneReportsANamedSkippedFrameForItsRowsAndResetsTheCount) {
  ScriptedDriver driver(4, {1}, ScriptedDriver::OnFailure::kAdvance);
  FrameStream stream(driver, quiet());
  EXPECT_EQ(stream.readOne().kind, FrameStream::ReadKind::kFrame);
  const FrameStream::ReadOne skipped = stream.readOne();
  EXPECT_EQ(skipped.kind, FrameStream::ReadKind::kSkipped);
  EXPECT_NE(skipped.status.message().find("truncated scan"), std::string::npos);
  EXPECT_EQ(stream.failuresInRow(), 0);
  const auto failures = stream.takeReadFailures();
  ASSERT_EQ(failures.size(), 1u);
  EXPECT_EQ(failures[0].index, 1);
}

TEST(FrameStreamTest, ADriversExceptionIsAFailureNamingTheCall) {
  ListDriver driver({core::StatusCode::kOk, core::StatusCode::kOk, core::StatusCode::kOk}, 1);
  FrameStream stream(driver, quiet());
  EXPECT_EQ(stream.readOne().kind, FrameStream::ReadKind::kFrame);
  const FrameStream::ReadOne read = stream.readOne();
  EXPECT_EQ(read.kind, FrameStream::ReadKind::kFailed);
  EXPECT_EQ(read.status.code(), core::StatusCode::kInternal);
  EXPECT_NE(read.status.message().find("next() threw: socket closed"), std::string::npos);
  auto next = stream.next();  // the offline read goes on past it
  ASSERT_TRUE(next.hasValue());
  ASSERT_TRUE(next.value());
  EXPECT_EQ(next.value()->index, 2);
}

}  // namespace
}  // namespace orfield::pipeline
