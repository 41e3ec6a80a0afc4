// FrameStream: a driver's frames in stream order, each with the wall time of its read. A frame
// the driver cannot deliver is logged and counted and the stream goes on; ten failures in a row
// stop it with the last error.
#pragma once

#include <spdlog/logger.h>

#include <cstdint>
#include <deque>
#include <memory>

#include "orfield/core/expected.hpp"
#include "orfield/core/frame.hpp"
#include "orfield/core/pose.hpp"
#include "orfield/export.hpp"
#include "orfield/plugin/driver.hpp"

namespace orfield::pipeline {

class ORFIELD_API FrameStream {
 public:
  FrameStream(plugin::Driver& driver, std::shared_ptr<spdlog::logger> logger)
      : driver_(driver), logger_(std::move(logger)) {}

  // The next frame, or null at the end of the data.
  core::Expected<std::shared_ptr<core::Frame>> next();
  double lastReadMs() const { return last_read_ms_; }  // of the frame next() returned
  std::int64_t errors() const { return errors_; }      // frames the driver failed so far

 private:
  plugin::Driver& driver_;
  std::shared_ptr<spdlog::logger> logger_;
  double last_read_ms_ = 0.0;
  std::int64_t errors_ = 0;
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
