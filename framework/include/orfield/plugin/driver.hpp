// Driver: a plugin that produces frames (simulator, dataset replay, a vehicle) and, in closed
// loop, takes the planned trajectory back.
#pragma once

#include <cstdint>

#include "orfield/core/frame.hpp"
#include "orfield/core/path.hpp"
#include "orfield/plugin/plugin_base.hpp"

namespace orfield::plugin {

class ORFIELD_API Driver : public PluginBase {
 public:
  // Fills *frame with the next frame; returns kEndOfData after the last one.
  virtual core::Status next(core::Frame* frame) = 0;

  // Closed loop: the trajectory planned for the last frame (ego frame of that frame). When
  // planned.stamps_s is not empty, its first entry is the time (the frames' clock) at which the
  // plan becomes available, i.e. the frame's stamp plus the planning latency: until then the
  // vehicle keeps following its previous plan. An empty trajectory stops the vehicle. Open-loop
  // drivers keep this default and report kUnimplemented.
  virtual core::Status command(const core::Trajectory& planned);

  // Number of frames when known, -1 otherwise.
  virtual std::int64_t frameCount() const;
};

}  // namespace orfield::plugin
