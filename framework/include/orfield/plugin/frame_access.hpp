// Random access to a driver's frames (Driver::seek) and the pose-only reads a seeking runner walks
// the stream with. Two conventions every driver that implements seek follows:
// * Seek positions count the frames next() delivers from the start: seek(0) is the first frame,
//   seek(i) the i-th, whatever Frame::index they carry (a replay with start_frame or stride
//   numbers its frames differently). seek(i) with i at or past the end makes next() report
//   kEndOfData; a negative i is kInvalidArgument.
// * A pose-only read: next() called with a frame marked by requestPoseOnly() fills only the
//   frame's sequence, index, stamp, pose and route (no scan, no ground truth, no drive report)
//   and advances as a whole read does. Drivers that ignore the mark deliver the whole frame, which
//   is also correct, only slower. The runner reads every frame of the stream this way to rebuild
//   the state a frame needs from the frames before it (causal route localisation, past poses).
#pragma once

#include <cstdint>

#include "orfield/core/frame.hpp"

namespace orfield::plugin {

// The Frame::index a runner puts in the frame it passes to next() to ask for a pose-only read.
inline constexpr std::int64_t kPoseOnlyRequest = -2;

// Marks `frame` (reset to a default frame) as a pose-only request.
inline void requestPoseOnly(core::Frame* frame) {
  *frame = core::Frame{};
  frame->index = kPoseOnlyRequest;
}

// Whether the frame passed to next() asks for a pose-only read (check before filling it).
inline bool isPoseOnlyRequest(const core::Frame& frame) { return frame.index == kPoseOnlyRequest; }

}  // namespace orfield::plugin
