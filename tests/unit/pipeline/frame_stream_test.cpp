// FrameStream against scripted drivers: a frame the driver names and skips costs only itself (the
// stream records it and goes on, however many there are), a driver that fails without advancing
// stops the stream after ten failures in a row (issue 16 item 4).
#include "orfield/pipeline/frame_stream.hpp"

#include <gtest/gtest.h>

#include <set>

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

}  // namespace
}  // namespace orfield::pipeline
