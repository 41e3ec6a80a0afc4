// ClosedLoopDrive: the simulated vehicle of a closed-loop run between two scans. It integrates
// the Vehicle in small steps, switching to each commanded plan at the time it becomes available
// (the planning latency), checks every step with the InterventionMonitor and, after an
// intervention, puts the car back on the reference. Map frame [m], simulated time [s].
#pragma once

#include "orfield/core/frame.hpp"
#include "orfield/core/path.hpp"
#include "orfield/core/pose.hpp"
#include "orfield/export.hpp"
#include "orfield/sim/intervention_monitor.hpp"
#include "orfield/sim/vehicle.hpp"

namespace orfield::sim {

class ORFIELD_API ClosedLoopDrive {
 public:
  // The car starts standing at the reference's start (or `start_s_m` along it).
  ClosedLoopDrive(const VehicleParams& vehicle, const InterventionParams& interventions,
                  const core::Path& reference_map, DriveWorld world, double step_s = 0.01);

  // A plan in the ego frame of `planned_from` (the car's pose at its scan), available at
  // `available_s`. An empty plan stops the car.
  void command(const core::Path& plan_ego, const core::Pose2& planned_from, double available_s);
  // Advances the clock to `until_s` and reports what the car did on the way.
  core::DriveReport advance(double until_s);

  const core::Pose2& pose() const { return vehicle_.pose(); }
  double timeS() const { return vehicle_.timeS(); }
  double progressM() const { return monitor_.progressM(); }  // along the reference
  const ReferenceTrack& reference() const { return reference_; }

 private:
  ReferenceTrack reference_;
  std::shared_ptr<const core::Path> reference_path_;
  Vehicle vehicle_;
  InterventionMonitor monitor_;
  DriveWorld world_;
  double step_s_;
};

}  // namespace orfield::sim
