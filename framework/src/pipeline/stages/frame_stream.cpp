#include "orfield/pipeline/stages/frame_stream.hpp"

#include <algorithm>
#include <exception>

#include "orfield/plugin/frame_access.hpp"

#include "elapsed.hpp"

namespace orfield::pipeline {
namespace {

constexpr std::int64_t kUnnamed = -1;  // the index a driver leaves when it names no frame

std::string positionText(std::size_t position) { return "position " + std::to_string(position); }

}  // namespace

bool FrameStream::isNewNamedFrame(const core::Frame& frame) const {
  if (frame.index == kUnnamed || frame.index == plugin::kPoseOnlyRequest) return false;
  return !have_last_ || frame.sequence != last_sequence_ || frame.index != last_index_;
}

void FrameStream::noteDelivered(const core::Frame& frame) {
  have_last_ = true;
  last_sequence_ = frame.sequence;
  last_index_ = frame.index;
}

core::Status FrameStream::callNext(core::Frame* frame) {
  try {
    return driver_.next(frame);
  } catch (const std::exception& e) {
    return core::internalError(std::string("driver next() threw: ") + e.what());
  } catch (...) {
    return core::internalError("driver next() threw an unknown exception");
  }
}

core::Status FrameStream::tooManyFailures(const core::Status& last) const {
  return last.withContext("driver failed " + std::to_string(max_failures_) +
                          " frames in a row, stopping; last error");
}

FrameStream::ReadOne FrameStream::readOnce() {
  auto frame = std::make_shared<core::Frame>();
  frame->index = kUnnamed;
  ++whole_reads_;
  ReadOne out;
  out.status = callNext(frame.get());
  const core::Status& st = out.status;
  if (st.code() == core::StatusCode::kEndOfData) return out;  // kEnd
  if (st.isOk()) {
    noteDelivered(*frame);
    failures_in_row_ = 0;
    out.kind = ReadKind::kFrame;
    out.frame = std::move(frame);
    return out;
  }
  ++errors_;
  if (isNewNamedFrame(*frame)) {  // the driver skipped this frame: it costs only its rows
    ++read_failures_;
    logger_->error("driver: frame {} of sequence '{}' skipped: {}", frame->index, frame->sequence,
                   st.toString());
    pending_.push_back({frame->sequence, frame->index, st});
    noteDelivered(*frame);
    failures_in_row_ = 0;
    out.kind = ReadKind::kSkipped;
    return out;
  }
  if (st.code() == core::StatusCode::kTimeout) {
    logger_->warn("driver: {}", st.toString());
    out.kind = ReadKind::kTimeout;
    return out;
  }
  ++failures_in_row_;
  logger_->error("driver: {}", st.toString());
  out.kind = ReadKind::kFailed;
  return out;
}

FrameStream::ReadOne FrameStream::readOne() {
  if (seeking_) {
    return {ReadKind::kFailed, nullptr,
            core::failedPrecondition("frame stream: readOne() on a seeking stream (planReads)")};
  }
  const auto t0 = Clock::now();
  ReadOne read = readOnce();
  last_read_ms_ = msSince(t0);
  last_whole_ = true;
  return read;
}

core::Expected<std::shared_ptr<core::Frame>> FrameStream::next() {
  return seeking_ ? nextSeeking() : nextSequential();
}

// The offline read: a timeout is retried and counted as a failure (no data will come later).
core::Expected<std::shared_ptr<core::Frame>> FrameStream::nextSequential() {
  for (;;) {
    ReadOne read = readOne();
    switch (read.kind) {
      case ReadKind::kEnd:
        return std::shared_ptr<core::Frame>();
      case ReadKind::kFrame:
        return std::move(read.frame);
      case ReadKind::kSkipped:
        continue;
      case ReadKind::kTimeout:
        ++failures_in_row_;
        [[fallthrough]];
      case ReadKind::kFailed:
        if (gaveUp()) return tooManyFailures(read.status);
    }
  }
}

// Pose-only frames come from the walk; a whole one is read at its position (seeking there when
// the driver is elsewhere) with the sequential read's failure handling.
core::Expected<std::shared_ptr<core::Frame>> FrameStream::nextSeeking() {
  for (;;) {
    if (position_ >= planned_.size()) return std::shared_ptr<core::Frame>();
    const Planned& planned = planned_[position_];
    if (!planned.whole) {
      ++position_;
      last_whole_ = false;
      last_read_ms_ = 0.0;
      noteDelivered(*planned.pose_only);
      return planned.pose_only;
    }
    const auto t0 = Clock::now();
    if (driver_at_ != position_) {
      ORFIELD_RETURN_IF_ERROR(driver_.seek(static_cast<std::int64_t>(position_))
                                  .withContext("driver seek(" + std::to_string(position_) + ")"));
      driver_at_ = position_;
    }
    ReadOne read = readOnce();
    last_read_ms_ = msSince(t0);
    last_whole_ = true;
    if (read.kind == ReadKind::kEnd) {
      return core::internalError("driver: seek(" + std::to_string(position_) +
                                 ") then next() reports the end, but its pose-only walk had " +
                                 std::to_string(planned_.size()) + " frames");
    }
    if (read.kind == ReadKind::kTimeout) ++failures_in_row_;
    if (read.kind == ReadKind::kFailed || read.kind == ReadKind::kTimeout) {
      if (gaveUp()) return tooManyFailures(read.status);
      continue;
    }
    ++position_;
    ++driver_at_;
    if (read.kind == ReadKind::kSkipped) continue;
    const core::Frame& walked = *planned.pose_only;
    const core::Frame& frame = *read.frame;
    if (frame.index != walked.index || frame.sequence != walked.sequence) {
      return core::internalError(
          "driver: the whole read at " + positionText(position_ - 1) + " delivered frame " +
          std::to_string(frame.index) + " of sequence '" + frame.sequence +
          "', its pose-only read frame " + std::to_string(walked.index) + " of '" +
          walked.sequence + "' (seek and pose-only reads must agree)");
    }
    return std::move(read.frame);
  }
}

core::Status FrameStream::walkPoses() {
  planned_.clear();
  for (;;) {
    auto frame = std::make_shared<core::Frame>();
    plugin::requestPoseOnly(frame.get());
    ++pose_reads_;
    const core::Status st = driver_.next(frame.get());
    if (st.code() == core::StatusCode::kEndOfData) return core::Status::ok();
    if (!st.isOk()) return st.withContext("pose-only read at " + positionText(planned_.size()));
    frame->cloud = {};  // a driver that ignored the request: keep only what pose-only holds
    frame->ground_truth.reset();
    frame->drive.reset();
    planned_.push_back({std::move(frame), false});
  }
}

void FrameStream::markWhole(const ReadPlan& plan) {
  ShardedFrames mine(plan.frames, plan.shard);
  for (std::size_t k = 0; k < planned_.size(); ++k) {
    const core::Frame& f = *planned_[k].pose_only;
    if (!mine.take(f.index) || (plan.done && plan.done(f.sequence, f.index))) continue;
    for (std::size_t j = k - std::min(k, plan.history); j <= k; ++j) planned_[j].whole = true;
  }
}

core::Expected<bool> FrameStream::planReads(const ReadPlan& plan) {
  const core::Status can = driver_.seek(0);
  if (can.code() == core::StatusCode::kUnimplemented) {
    logger_->debug("frame stream: the driver cannot seek ({}): reading sequentially",
                   can.message());
    return false;
  }
  ORFIELD_RETURN_IF_ERROR(can.withContext("driver seek(0)"));
  const core::Status walked = walkPoses();
  if (!walked.isOk()) {
    logger_->warn("frame stream: {}; reading sequentially", walked.toString());
    planned_.clear();
    ORFIELD_RETURN_IF_ERROR(driver_.seek(0).withContext("driver seek(0)"));
    return false;
  }
  markWhole(plan);
  ORFIELD_RETURN_IF_ERROR(driver_.seek(0).withContext("driver seek(0)"));
  seeking_ = true;
  position_ = driver_at_ = 0;
  const auto whole =
      std::count_if(planned_.begin(), planned_.end(), [](const Planned& p) { return p.whole; });
  logger_->info("frame stream: seeking, {} of {} frames read whole, the rest pose-only", whole,
                planned_.size());
  return true;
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
