// Route registration: aligns a GPS track (time, lat, lon) to a pose trajectory (LiDAR frame of
// scan 0, times from the sequence start) with a robust 2-D rigid transform, searching the unknown
// time offset between the two clocks, and carries an OSM route (lat, lon) into the pose frame,
// resampled at 0.5 m: the paper's guidance_osm.txt. Distances in metres, times in seconds.
#pragma once

#include <vector>

#include "orfield/core/expected.hpp"
#include "orfield/core/path.hpp"
#include "orfield/core/pose.hpp"
#include "orfield/export.hpp"
#include "orfield/io/gps_csv.hpp"

namespace orfield::geo {

// Sanity thresholds (issue 16 item 8). A GPS track that stays within kMinTrackExtent_m of its
// first sample while the poses move farther is stationary and refused; a registration whose
// median cross-track residual exceeds kMaxMedianResidual_m is refused naming it (KITTI 08
// registers with 1.22 m; GPS noise is 1-4 m).
inline constexpr double kMinTrackExtent_m = 10.0;
inline constexpr double kMaxMedianResidual_m = 10.0;
// A route CSV point farther than this from the previous one is refused (HMI routes: 2 m steps).
inline constexpr double kMaxRouteSegment_m = 1000.0;

struct RegistrationParams {
  double coarse_step_s = 1.0;  // time-offset search step, whole overlap
  double fine_step_s = 0.1;    // refinement step, +-2 coarse steps around the best
  double inlier_factor = 3.0;  // residuals above factor * median are dropped when refitting
  double resample_m = 0.5;     // spacing of the output route
  int coarse_stride = 10;      // every n-th pose in the coarse search
  double window_s = 5.0;       // cross-track refinement: track points within +-window of a pose
  double keep_fraction = 0.5;  // cross-track refinement: refit on the best half (trimmed)

  core::Status validate() const;
};

struct RegistrationResult {
  core::Pose2 enu_to_poses;        // p_poses = enu_to_poses * p_enu
  double time_offset_s = 0.0;      // pose time t matches GPS time track[0].time_s + offset + t
  double median_residual_m = 0.0;  // cross-track: pose to registered track, over all poses
  double p90_residual_m = 0.0;
  double time_matched_median_m = 0.0;  // pose to track point at the same time (before refining)
  std::size_t matched = 0;             // pose samples inside the GPS track's time span
  core::Path route;                    // the route in the pose frame, resampled
};

// `poses` and `times_s` have one entry per frame; the track needs >= 10 samples with
// increasing times and must move (kMinTrackExtent_m), the route >= 2 points. A fit whose median
// residual exceeds kMaxMedianResidual_m is an error naming the residual.
ORFIELD_API core::Expected<RegistrationResult> registerRoute(
    const std::vector<io::GpsSample>& track, const std::vector<io::GpsSample>& route,
    const std::vector<core::Pose3>& poses, const std::vector<double>& times_s,
    const RegistrationParams& params = {});

}  // namespace orfield::geo
