// FrameStream: a driver's frames in stream order, each with the wall time of its read. Two kinds
// of driver failure:
// * a frame the driver could not read (a bad scan or label file): the driver names it in the
//   frame it was given (sequence, index) and advances, so its next call delivers the next frame.
//   The stream records it (`takeReadFailures`, for the runner's `read_failed` rows) and goes on;
//   such failures never stop the stream.
// * a driver that truly fails (names no frame, or the same frame again: it did not advance): the
//   failure is logged and counted and the stream retries; `kMaxConsecutiveFailures` (ten) in a
//   row stop it with the last error. This is the one definition of "too many errors in a row"
//   for every runner (serve passes its --max-errors, default the same ten).
// A driver's exception from next() is a kInternal failure naming the call.
// Two ways to read: next() (ablate, robustness, drive: retries inside, returns a frame, the end or
// the stop) and readOne() (serve: one driver call per call, every outcome handed back, since each
// failed read is a cycle of its own there), with the same classification and the same count.
// Seeking (planReads, for a driver that implements Driver::seek, plugin/frame_access.hpp): the
// stream first walks the driver pose-only, then reads whole only the frames a run evaluates and
// the scan history before each; every other frame is delivered pose-only (sequence, index, stamp,
// pose, route), which is all the runner's state takes from it (route localisation, past poses).
// The frames are the same, in the same order, as a sequential read would deliver.
#pragma once

#include <spdlog/logger.h>

#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "orfield/core/expected.hpp"
#include "orfield/core/frame.hpp"
#include "orfield/core/pose.hpp"
#include "orfield/export.hpp"
#include "orfield/pipeline/settings/selection.hpp"
#include "orfield/plugin/driver.hpp"

namespace orfield::pipeline {

// A frame the driver named in a failed next() and skipped.
struct FrameReadFailure {
  std::string sequence;
  std::int64_t index = 0;
  core::Status status;
};

// Which frames a seeking stream reads whole: this shard's selected frames not yet done, and the
// `history` frames before each (the observer's past scans: observe::scanHistoryFrames).
struct ReadPlan {
  FrameSelection frames;
  Shard shard;
  std::size_t history = 0;
  // Frames already evaluated (a resumed run folder): read pose-only. Null = none.
  std::function<bool(const std::string& sequence, std::int64_t index)> done;
};

class ORFIELD_API FrameStream {
 public:
  static constexpr int kMaxConsecutiveFailures = 10;  // of a driver that does not advance

  // `max_failures_in_row` (>= 1): the failures in a row that stop the stream.
  FrameStream(plugin::Driver& driver, std::shared_ptr<spdlog::logger> logger,
              int max_failures_in_row = kMaxConsecutiveFailures)
      : driver_(driver), logger_(std::move(logger)), max_failures_(max_failures_in_row) {}

  // What one driver call gave: a frame, the end of the data, a frame the driver named and skipped
  // (recorded for takeReadFailures), a timeout (kTimeout: no data yet; not a failure here) or a
  // failure. `status`: the driver's status when not a frame.
  enum class ReadKind { kFrame, kEnd, kSkipped, kTimeout, kFailed };
  struct ReadOne {
    ReadKind kind = ReadKind::kEnd;
    std::shared_ptr<core::Frame> frame;  // kFrame
    core::Status status;
  };

  // Before the first next(): seek where the driver can. Returns whether the stream seeks; a
  // driver whose seek is kUnimplemented, or whose pose-only walk fails (logged), is read
  // sequentially. Other seek errors are returned.
  core::Expected<bool> planReads(const ReadPlan& plan);

  // The next frame, or null at the end of the data. Unreadable frames met on the way are
  // recorded (takeReadFailures), in stream order, before the frame returned.
  core::Expected<std::shared_ptr<core::Frame>> next();
  // One driver call (sequential streams only: not after planReads seeks). A frame or a skip
  // resets the failures in a row, a failure adds one; gaveUp() then says the limit is reached.
  ReadOne readOne();
  int failuresInRow() const { return failures_in_row_; }
  bool gaveUp() const { return failures_in_row_ >= max_failures_; }
  int maxFailuresInRow() const { return max_failures_; }

  double lastReadMs() const { return last_read_ms_; }  // of the frame next() returned
  bool lastWasWhole() const { return last_whole_; }    // false: a pose-only frame (seeking)
  std::int64_t errors() const { return errors_; }      // failed next() calls so far, both kinds
  std::int64_t readFailures() const { return read_failures_; }  // unreadable frames so far
  std::int64_t wholeReads() const { return whole_reads_; }  // driver next() calls for whole frames
  std::int64_t poseReads() const { return pose_reads_; }    // pose-only reads (seeking)
  bool seeking() const { return seeking_; }
  // The unreadable frames recorded since the last call.
  std::vector<FrameReadFailure> takeReadFailures();

 private:
  struct Planned {
    std::shared_ptr<core::Frame> pose_only;
    bool whole = false;
  };

  ReadOne readOnce();
  core::Status callNext(core::Frame* frame);
  core::Status tooManyFailures(const core::Status& last) const;
  core::Expected<std::shared_ptr<core::Frame>> nextSequential();
  core::Expected<std::shared_ptr<core::Frame>> nextSeeking();
  core::Status walkPoses();
  void markWhole(const ReadPlan& plan);
  void noteDelivered(const core::Frame& frame);
  bool isNewNamedFrame(const core::Frame& frame) const;

  plugin::Driver& driver_;
  std::shared_ptr<spdlog::logger> logger_;
  int max_failures_ = kMaxConsecutiveFailures;
  int failures_in_row_ = 0;
  double last_read_ms_ = 0.0;
  bool last_whole_ = true;
  std::int64_t errors_ = 0;
  std::int64_t read_failures_ = 0;
  std::int64_t whole_reads_ = 0;
  std::int64_t pose_reads_ = 0;
  std::vector<FrameReadFailure> pending_;
  bool have_last_ = false;  // (last_sequence_, last_index_): the last frame delivered or named
  std::string last_sequence_;
  std::int64_t last_index_ = 0;
  // Seeking: every position of the stream, the next one to deliver and the driver's.
  bool seeking_ = false;
  std::vector<Planned> planned_;
  std::size_t position_ = 0;
  std::size_t driver_at_ = 0;
};

// The ego poses (map frame) of the frames streamed so far, the latest 600: the past the ground
// truth of the current frame is cut with.
class ORFIELD_API PoseHistory {
 public:
  void push(const core::Pose2& pose);
  const std::deque<core::Pose2>& poses() const { return poses_; }

 private:
  std::deque<core::Pose2> poses_;
};

}  // namespace orfield::pipeline
