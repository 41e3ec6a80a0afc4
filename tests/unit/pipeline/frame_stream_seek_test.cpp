// FrameStream seeking against a counting driver: it reads whole only the frames of its shard and
// the scan history before each (every other frame pose-only), delivers every frame in the
// sequential order, falls back to reading everything from a driver that cannot seek, and refuses
// a driver whose seek and pose-only reads disagree.
#include <gtest/gtest.h>

#include <set>

#include "orfield/log/logging.hpp"
#include "orfield/pipeline/stages/frame_stream.hpp"
#include "orfield/plugin/frame_access.hpp"

namespace orfield::pipeline {
namespace {

// Frames 0..count-1 of sequence "07", pose x = index; counts whole and pose-only reads. With
// `can_seek` false it keeps the default seek (kUnimplemented); `seek_offset` makes seek(i), i > 0,
// land on frame i + offset (a broken driver).
class CountingDriver : public plugin::Driver {
 public:
  CountingDriver(int count, bool can_seek, int seek_offset = 0)
      : count_(count), can_seek_(can_seek), seek_offset_(seek_offset) {}
  core::Status configure(const plugin::PluginContext&) override { return core::Status::ok(); }
  core::Status next(core::Frame* frame) override {
    if (next_ >= count_) return {core::StatusCode::kEndOfData, "end"};
    const bool pose_only = plugin::isPoseOnlyRequest(*frame);
    frame->sequence = "07";
    frame->index = next_;
    frame->pose = core::Pose3::Identity();
    frame->pose.translation().x() = next_;
    frame->cloud = {};
    if (pose_only) {
      ++pose_reads;
    } else {
      ++whole_reads;
      read.insert(next_);
      frame->cloud.points.push_back({1.f, 0.f, 0.f, 0.f});
    }
    ++next_;
    return core::Status::ok();
  }
  core::Status seek(std::int64_t position) override {
    if (!can_seek_) return Driver::seek(position);
    next_ = static_cast<int>(position) + (position > 0 ? seek_offset_ : 0);
    return core::Status::ok();
  }
  std::int64_t frameCount() const override { return count_; }

  int whole_reads = 0, pose_reads = 0;
  std::set<int> read;  // frames read whole

 private:
  int count_;
  bool can_seek_;
  int seek_offset_;
  int next_ = 0;
};

std::shared_ptr<spdlog::logger> quiet() { return log::makeLogger("test", spdlog::level::off); }

struct Streamed {
  std::vector<std::int64_t> indices;
  std::set<std::int64_t> whole;  // delivered whole
};

Streamed streamAll(FrameStream& stream) {
  Streamed out;
  for (;;) {
    auto next = stream.next();
    EXPECT_TRUE(next.hasValue()) << next.status().message();
    if (!next || !next.value()) break;
    const core::Frame& f = *next.value();
    EXPECT_DOUBLE_EQ(f.pose.translation().x(), static_cast<double>(f.index));
    out.indices.push_back(f.index);
    if (stream.lastWasWhole()) {
      EXPECT_EQ(f.cloud.size(), 1u) << "frame " << f.index;
      out.whole.insert(f.index);
    }
  }
  return out;
}

std::vector<std::int64_t> upTo(int n) {
  std::vector<std::int64_t> v;
  for (int i = 0; i < n; ++i) v.push_back(i);
  return v;
}

TEST(FrameStreamSeekTest, AShardReadsWholeOnlyItsFramesAndTheHistoryBeforeEach) {
  CountingDriver driver(30, true);
  FrameStream stream(driver, quiet());
  ReadPlan plan;
  plan.frames = FrameSelection{0, 20, 2};  // 0, 2, ..., 18: shard 1/3 takes 2, 8, 14
  plan.shard = Shard{1, 3};
  plan.history = 2;
  auto seeking = stream.planReads(plan);
  ASSERT_TRUE(seeking.hasValue()) << seeking.status().message();
  EXPECT_TRUE(seeking.value());
  const Streamed s = streamAll(stream);
  EXPECT_EQ(s.indices, upTo(30));  // every frame, in order, as a sequential read
  const std::set<std::int64_t> expected = {0, 1, 2, 6, 7, 8, 12, 13, 14};
  EXPECT_EQ(s.whole, expected);
  EXPECT_EQ(driver.read, (std::set<int>{0, 1, 2, 6, 7, 8, 12, 13, 14}));
  EXPECT_EQ(driver.whole_reads, 9);
  EXPECT_EQ(stream.wholeReads(), 9);
  EXPECT_EQ(driver.pose_reads, 30);
}

TEST(FrameStreamSeekTest, FramesAlreadyDoneAreReadPoseOnly) {
  CountingDriver driver(10, true);
  FrameStream stream(driver, quiet());
  ReadPlan plan;
  plan.done = [](const std::string& seq, std::int64_t i) { return seq == "07" && i < 7; };
  ASSERT_TRUE(stream.planReads(plan).value());
  const Streamed s = streamAll(stream);
  EXPECT_EQ(s.indices, upTo(10));
  EXPECT_EQ(s.whole, (std::set<std::int64_t>{7, 8, 9}));
  EXPECT_EQ(driver.whole_reads, 3);
}

TEST(FrameStreamSeekTest, ADriverThatCannotSeekIsReadSequentially) {
  CountingDriver driver(12, false);
  FrameStream stream(driver, quiet());
  ReadPlan plan;
  plan.shard = Shard{0, 4};
  auto seeking = stream.planReads(plan);
  ASSERT_TRUE(seeking.hasValue());
  EXPECT_FALSE(seeking.value());
  EXPECT_FALSE(stream.seeking());
  const Streamed s = streamAll(stream);
  EXPECT_EQ(s.indices, upTo(12));
  EXPECT_EQ(s.whole.size(), 12u);
  EXPECT_EQ(driver.whole_reads, 12);
  EXPECT_EQ(driver.pose_reads, 0);
}

TEST(FrameStreamSeekTest, ASeekThatLandsOnAnotherFrameIsAnErrorNamingBoth) {
  CountingDriver driver(12, true, 1);
  FrameStream stream(driver, quiet());
  ReadPlan plan;
  plan.shard = Shard{1, 2};  // frames 1, 3, ...: the first needs a seek
  ASSERT_TRUE(stream.planReads(plan).value());
  auto first = stream.next();  // frame 0: pose-only
  ASSERT_TRUE(first.hasValue() && first.value());
  EXPECT_FALSE(stream.lastWasWhole());
  auto second = stream.next();
  ASSERT_FALSE(second.hasValue());
  EXPECT_NE(second.status().message().find("delivered frame 2"), std::string::npos)
      << second.status().message();
  EXPECT_NE(second.status().message().find("pose-only read frame 1"), std::string::npos);
}

}  // namespace
}  // namespace orfield::pipeline
