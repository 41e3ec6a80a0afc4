// FrameStream: a driver's frames in stream order, each with the wall time of its read. Two kinds
// of driver failure:
// * a frame the driver could not read (a bad scan or label file): the driver names it in the
//   frame it was given (sequence, index) and advances, so its next call delivers the next frame.
//   The stream records it (`takeReadFailures`, for the runner's `read_failed` rows) and goes on;
//   such failures never stop the stream.
// * a driver that truly fails (names no frame, or the same frame again: it did not advance): the
//   failure is logged and counted and the stream retries; ten in a row stop it with the last
//   error.
#pragma once

#include <spdlog/logger.h>

#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "orfield/core/expected.hpp"
#include "orfield/core/frame.hpp"
#include "orfield/core/pose.hpp"
#include "orfield/export.hpp"
#include "orfield/plugin/driver.hpp"

namespace orfield::pipeline {

// A frame the driver named in a failed next() and skipped.
struct FrameReadFailure {
  std::string sequence;
  std::int64_t index = 0;
  core::Status status;
};

class ORFIELD_API FrameStream {
 public:
  static constexpr int kMaxConsecutiveFailures = 10;  // of a driver that does not advance

  FrameStream(plugin::Driver& driver, std::shared_ptr<spdlog::logger> logger)
      : driver_(driver), logger_(std::move(logger)) {}

  // The next frame, or null at the end of the data. Unreadable frames met on the way are
  // recorded (takeReadFailures), in stream order, before the frame returned.
  core::Expected<std::shared_ptr<core::Frame>> next();
  double lastReadMs() const { return last_read_ms_; }  // of the frame next() returned
  std::int64_t errors() const { return errors_; }      // failed next() calls so far, both kinds
  std::int64_t readFailures() const { return read_failures_; }  // unreadable frames so far
  // The unreadable frames recorded since the last call.
  std::vector<FrameReadFailure> takeReadFailures();

 private:
  bool isNewNamedFrame(const core::Frame& frame) const;

  plugin::Driver& driver_;
  std::shared_ptr<spdlog::logger> logger_;
  double last_read_ms_ = 0.0;
  std::int64_t errors_ = 0;
  std::int64_t read_failures_ = 0;
  std::vector<FrameReadFailure> pending_;
  bool have_last_ = false;  // (last_sequence_, last_index_): the last frame delivered or named
  std::string last_sequence_;
  std::int64_t last_index_ = 0;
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
