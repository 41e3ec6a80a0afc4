#include "orfield/pipeline/frame_stream.hpp"

#include "elapsed.hpp"

namespace orfield::pipeline {

core::Expected<std::shared_ptr<core::Frame>> FrameStream::next() {
  for (int consecutive = 1;; ++consecutive) {
    auto frame = std::make_shared<core::Frame>();
    const auto t0 = Clock::now();
    const core::Status st = driver_.next(frame.get());
    last_read_ms_ = msSince(t0);
    if (st.code() == core::StatusCode::kEndOfData) return std::shared_ptr<core::Frame>();
    if (st.isOk()) return frame;
    ++errors_;
    logger_->error("driver: {}", st.toString());
    if (consecutive >= 10) {
      return st.withContext("driver failed 10 frames in a row, stopping; last error");
    }
  }
}

void PoseHistory::push(const core::Pose2& pose) {
  poses_.push_back(pose);
  if (poses_.size() > 600) poses_.pop_front();
}

}  // namespace orfield::pipeline
