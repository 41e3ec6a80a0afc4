// Vehicle: the closed-loop simulator's car, a kinematic bicycle (rear-axle reference point)
// with speed, acceleration and steering limits that tracks a planned path with pure pursuit.
// Plans arrive with the time they become available (the planning latency): until then the car
// keeps following its previous plan; without any plan it brakes to a stop. Map frame ENU [m],
// yaw [rad], speeds [m/s], simulated time [s].
#pragma once

#include <yaml-cpp/yaml.h>

#include <deque>
#include <string>

#include "orfield/core/expected.hpp"
#include "orfield/core/path.hpp"
#include "orfield/core/pose.hpp"
#include "orfield/export.hpp"

namespace orfield::sim {

struct ORFIELD_API VehicleParams {
  double wheelbase_m = 2.7;
  double max_steer_deg = 35.0;
  double max_steer_rate_deg_s = 90.0;
  double max_speed_mps = 6.0;
  double accel_mps2 = 1.5;
  double decel_mps2 = 3.0;
  double lateral_accel_mps2 = 1.5;  // speed limit on curved plans: v <= sqrt(a / |kappa|)
  double lookahead_m = 5.0;         // pure pursuit, at least this far along the plan
  double lookahead_s = 0.6;         // ... or speed x this, whichever is longer

  core::Status validate() const;
  // Keys as the fields; unknown keys and bad values are errors naming `origin` and the key.
  static core::Expected<VehicleParams> fromYaml(const YAML::Node& node, const std::string& origin);
};

class ORFIELD_API Vehicle {
 public:
  Vehicle(VehicleParams params, core::Pose2 pose);

  // A plan (map frame) that replaces the current one at `available_s`. An empty plan means
  // "stop" (the car brakes on its current steering).
  void schedulePlan(core::Path plan_map, double available_s);
  // Advances the car by dt_s, switching to a scheduled plan when its time has come.
  void step(double dt_s);
  // Puts the car at `pose`, standing, without plans (an intervention).
  void reset(const core::Pose2& pose);

  const core::Pose2& pose() const { return pose_; }
  double speedMps() const { return speed_; }
  double timeS() const { return time_; }
  bool hasPlan() const { return !plan_.empty(); }

 private:
  struct Pending {
    core::Path plan;
    double available_s;
  };
  void activateDuePlans();
  double targetSpeed(double curvature) const;
  double pursuitCurvature();

  VehicleParams params_;
  core::Pose2 pose_;
  double speed_ = 0.0, steer_ = 0.0, time_ = 0.0;
  core::Path plan_;
  double plan_length_m_ = 0.0;
  std::size_t plan_hint_ = 0;  // segment of the plan nearest to the car
  std::deque<Pending> pending_;
};

}  // namespace orfield::sim
