// Driver: a plugin that produces frames (simulator, dataset replay, a vehicle) and, in closed
// loop, takes the planned trajectory back.
#pragma once

#include <cstdint>
#include <string>

#include "orfield/core/frame.hpp"
#include "orfield/core/observation.hpp"
#include "orfield/core/or_field.hpp"
#include "orfield/core/path.hpp"
#include "orfield/plugin/plugin_base.hpp"

namespace orfield::plugin {

// What an online loop (`orfield serve`) computed in one cycle, for drivers that publish it (a
// vehicle's visualisation and status topics). Pointers are null where the cycle failed before
// that stage; they are valid only during the publish() call. Frames as in PlanRequest: the
// observation, field and path are in the ego frame of frame `frame_index`.
struct CycleReport {
  std::int64_t frame_index = -1;
  double stamp_s = 0.0;  // the frame's stamp [s]
  std::string method;    // "<field>/<planner>"
  const core::Observation* observation = nullptr;
  const core::OrField* field = nullptr;
  const core::Trajectory* path = nullptr;  // what command() was given (may be empty: a stop)
  double cycle_ms = 0.0;                   // scan arrival to command() [ms]
  bool late = false;                       // cycle_ms exceeded the deadline
  std::int64_t late_cycles = 0;            // since the loop started
  std::string stop_reason;                 // non-empty when `path` is a stop
  std::string last_error;                  // the last failed stage, empty when none
};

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

  // Random access: after seek(i), next() returns frame i exactly as a sequential read would
  // (the past scans, ground truth and route state it needs rebuilt), so a shard reads only its
  // own frames. Drivers that can only stream keep this default and report kUnimplemented; the
  // runner then reads sequentially.
  virtual core::Status seek(std::int64_t index);

  // Online loop only: what the cycle of the last frame computed (see CycleReport). Drivers with
  // nothing to publish keep this default, which does nothing and returns ok.
  virtual core::Status publish(const CycleReport& report);
};

}  // namespace orfield::plugin
