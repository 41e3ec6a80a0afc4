#include "orfield/pipeline/frame_stream.hpp"

#include "elapsed.hpp"

namespace orfield::pipeline {
namespace {

constexpr std::int64_t kUnnamed = -1;  // the index a driver leaves when it names no frame

}  // namespace

bool FrameStream::isNewNamedFrame(const core::Frame& frame) const {
  if (frame.index == kUnnamed) return false;
  return !have_last_ || frame.sequence != last_sequence_ || frame.index != last_index_;
}

core::Expected<std::shared_ptr<core::Frame>> FrameStream::next() {
  for (int consecutive = 0;;) {
    auto frame = std::make_shared<core::Frame>();
    frame->index = kUnnamed;
    const auto t0 = Clock::now();
    const core::Status st = driver_.next(frame.get());
    last_read_ms_ = msSince(t0);
    if (st.code() == core::StatusCode::kEndOfData) return std::shared_ptr<core::Frame>();
    if (st.isOk()) {
      have_last_ = true;
      last_sequence_ = frame->sequence;
      last_index_ = frame->index;
      return frame;
    }
    ++errors_;
    if (isNewNamedFrame(*frame)) {  // the driver skipped this frame: it costs only its rows
      ++read_failures_;
      logger_->error("driver: frame {} of sequence '{}' skipped: {}", frame->index, frame->sequence,
                     st.toString());
      pending_.push_back({frame->sequence, frame->index, st});
      have_last_ = true;
      last_sequence_ = frame->sequence;
      last_index_ = frame->index;
      consecutive = 0;
      continue;
    }
    logger_->error("driver: {}", st.toString());
    if (++consecutive >= kMaxConsecutiveFailures) {
      return st.withContext("driver failed 10 frames in a row, stopping; last error");
    }
  }
}

std::vector<FrameReadFailure> FrameStream::takeReadFailures() {
  std::vector<FrameReadFailure> out;
  out.swap(pending_);
  return out;
}

void PoseHistory::push(const core::Pose2& pose) {
  poses_.push_back(pose);
  if (poses_.size() > 600) poses_.pop_front();
}

}  // namespace orfield::pipeline
