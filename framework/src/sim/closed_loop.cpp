#include "orfield/sim/closed_loop.hpp"

#include <utility>

namespace orfield::sim {

ClosedLoopDrive::ClosedLoopDrive(const VehicleParams& vehicle,
                                 const InterventionParams& interventions,
                                 const core::Path& reference_map, DriveWorld world, double step_s)
    : reference_(reference_map),
      reference_path_(std::make_shared<const core::Path>(reference_.path())),
      vehicle_(vehicle, reference_.poseAt(0.0)),
      monitor_(interventions, reference_, 0.0),
      world_(std::move(world)),
      step_s_(step_s) {}

void ClosedLoopDrive::command(const core::Path& plan_ego, const core::Pose2& planned_from,
                              double available_s) {
  core::Path plan_map;
  plan_map.points.reserve(plan_ego.size());
  for (const Eigen::Vector2d& p : plan_ego.points)
    plan_map.points.push_back(planned_from.transform(p));
  vehicle_.schedulePlan(std::move(plan_map), available_s);
}

core::DriveReport ClosedLoopDrive::advance(double until_s) {
  core::DriveReport report;
  report.reference = reference_path_;
  while (vehicle_.timeS() < until_s - 1e-9 && !monitor_.finished()) {
    vehicle_.step(std::min(step_s_, until_s - vehicle_.timeS()));
    report.driven.push_back(vehicle_.pose());
    if (auto failure = monitor_.check(vehicle_.timeS(), vehicle_.pose(), world_)) {
      report.interventions.push_back(std::move(*failure));
      vehicle_.reset(monitor_.resumePose());
      report.driven.push_back(vehicle_.pose());
    }
  }
  report.progress_m = monitor_.progressM();
  report.cross_track_m = monitor_.crossTrackM();
  report.finished = monitor_.finished();
  return report;
}

}  // namespace orfield::sim
