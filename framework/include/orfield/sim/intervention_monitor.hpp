// Interventions of a closed-loop drive, decided as a safety driver would: the car hits an
// obstacle (collision), leaves the drivable surface (off_road), strays from the reference
// trajectory by more than a set distance (off_route: a wrong branch), or makes no progress along
// the reference for a set time (no_progress). After one, the car is put back on the reference a
// few metres past the failure. The reference is a manual drive of the scene (map frame [m]);
// progress is arc length along it, found near the current progress so that a road driven twice
// (into a dead end and back) is not confused.
#pragma once

#include <yaml-cpp/yaml.h>

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "orfield/core/expected.hpp"
#include "orfield/core/frame.hpp"
#include "orfield/core/path.hpp"
#include "orfield/core/pose.hpp"
#include "orfield/export.hpp"

namespace orfield::sim {

struct ORFIELD_API InterventionParams {
  double off_route_m = 6.0;     // off_route beyond this distance from the reference
  double no_progress_s = 15.0;  // no_progress: less than min_progress_m in this time
  double min_progress_m = 2.0;
  double resume_ahead_m = 8.0;  // the car is put back this far past the failure
  double search_back_m = 15.0;  // the progress search window around the current progress
  double search_ahead_m = 40.0;
  double car_front_m = 3.6;  // footprint from the rear axle (collision, off_road)
  double car_rear_m = 0.9;
  double car_half_width_m = 0.9;

  core::Status validate() const;
  static core::Expected<InterventionParams> fromYaml(const YAML::Node& node,
                                                     const std::string& origin);
};

// The reference trajectory resampled every 0.5 m with its arc length.
class ORFIELD_API ReferenceTrack {
 public:
  explicit ReferenceTrack(const core::Path& reference_map);
  struct Projection {
    double s_m = 0.0;         // arc length of the nearest reference point
    double distance_m = 0.0;  // to it
  };
  // The nearest point with arc length in [around_s - back_m, around_s + ahead_m].
  Projection project(const Eigen::Vector2d& p, double around_s, double back_m,
                     double ahead_m) const;
  core::Pose2 poseAt(double s_m) const;  // heading along the reference
  double lengthM() const { return s_.empty() ? 0.0 : s_.back(); }
  const core::Path& path() const { return path_; }

 private:
  core::Path path_;
  std::vector<double> s_;
};

// What the monitor asks of the world at a map point.
struct DriveWorld {
  std::function<bool(const Eigen::Vector2d&)> drivable;  // road or parking surface
  std::function<bool(const Eigen::Vector2d&)> occupied;  // an obstacle (building, car, tree)
};

class ORFIELD_API InterventionMonitor {
 public:
  InterventionMonitor(InterventionParams params, const ReferenceTrack& reference,
                      double start_s_m = 0.0);

  // Checks the car (rear-axle pose) at simulated time t_s. On a failure it returns the
  // intervention; resumePose() is then where the safety driver puts the car.
  std::optional<core::Intervention> check(double t_s, const core::Pose2& car,
                                          const DriveWorld& world);
  core::Pose2 resumePose() const { return resume_; }
  double progressM() const { return progress_s_; }
  double crossTrackM() const { return cross_track_m_; }
  bool finished() const;  // progress within 3 m of the reference's end

 private:
  std::optional<std::string> footprintFailure(const core::Pose2& car, const DriveWorld& world,
                                              std::string* detail) const;
  core::Intervention fail(double t_s, const core::Pose2& car, std::string cause,
                          std::string detail);

  InterventionParams params_;
  const ReferenceTrack& reference_;
  double progress_s_ = 0.0, cross_track_m_ = 0.0;
  double last_progress_s_ = 0.0, last_progress_t_ = 0.0;  // for no_progress
  core::Pose2 resume_;
};

}  // namespace orfield::sim
