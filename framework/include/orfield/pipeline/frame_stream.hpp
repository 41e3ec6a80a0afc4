// FrameStream: a driver's frames in stream order, each with the wall time of its read. Two kinds
// of driver failure:
// * a frame the driver could not read (a bad scan or label file): the driver names it in the
//   frame it was given (sequence, index) and advances, so its next call delivers the next frame.
//   The stream records it (`takeReadFailures`, for the runner's `read_failed` rows) and goes on;
//   such failures never stop the stream.
// * a driver that truly fails (names no frame, or the same frame again: it did not advance): the
//   failure is logged and counted and the stream retries; ten in a row stop it with the last
//   error.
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
#include "orfield/pipeline/selection.hpp"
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

  FrameStream(plugin::Driver& driver, std::shared_ptr<spdlog::logger> logger)
      : driver_(driver), logger_(std::move(logger)) {}

  // Before the first next(): seek where the driver can. Returns whether the stream seeks; a
  // driver whose seek is kUnimplemented, or whose pose-only walk fails (logged), is read
  // sequentially. Other seek errors are returned.
  core::Expected<bool> planReads(const ReadPlan& plan);

  // The next frame, or null at the end of the data. Unreadable frames met on the way are
  // recorded (takeReadFailures), in stream order, before the frame returned.
  core::Expected<std::shared_ptr<core::Frame>> next();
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
  enum class Read { kFrame, kEnd, kSkipped, kFailed };
  struct Planned {
    std::shared_ptr<core::Frame> pose_only;
    bool whole = false;
  };

  Read readOnce(std::shared_ptr<core::Frame>* frame, core::Status* status);
  core::Expected<std::shared_ptr<core::Frame>> nextSequential();
  core::Expected<std::shared_ptr<core::Frame>> nextSeeking();
  core::Status walkPoses();
  void markWhole(const ReadPlan& plan);
  void noteDelivered(const core::Frame& frame);
  bool isNewNamedFrame(const core::Frame& frame) const;

  plugin::Driver& driver_;
  std::shared_ptr<spdlog::logger> logger_;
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
