// GpsRoute: the ros1 driver's route from GPS + OSM. Collects GPS fixes (NavSatFix or a GPS CSV)
// and the scans' poses (map frame, both on the ROS clock) and, once there are enough fixes and
// the poses have travelled far enough, carries the OSM route (lat/lon, driving order) into the
// map frame with geo::registerRoute (2-D rigid transform + clock offset, route resampled 0.5 m);
// re-registers after every `every_fixes` new fixes. Metres, seconds.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "orfield/core/path.hpp"
#include "orfield/core/pose.hpp"
#include "orfield/core/status.hpp"
#include "orfield/io/gps_csv.hpp"
#include "ros1_types.hpp"

namespace orfield::ros1 {

struct GpsRouteOptions {
  int min_fixes = 20;          // before the first registration
  double min_travel_m = 30.0;  // path length of the poses before the first registration
  // Spread of the poses' heading before the first registration: on a straight drive the clock
  // offset (and so the route's along-track position) is not observable [deg].
  double min_turn_deg = 60.0;
  int every_fixes = 50;  // re-register after this many new fixes
};

class GpsRoute {
 public:
  GpsRoute(std::vector<io::GpsSample> osm_route, const GpsRouteOptions& options);

  // Samples older than the newest one held are ignored (a seek back, a re-sent fix).
  void addFix(const Fix& fix);
  void addPose(double stamp_s, const core::Pose3& pose);

  // Registers when due. Ok when a route is available (a failed re-registration keeps the last
  // route and records the error); else the reason: the fixes and metres it has and needs, or
  // the registration's error.
  core::Status update();

  std::shared_ptr<const core::Path> route() const { return route_; }
  double medianResidualM() const { return residual_m_; }  // NaN before the first registration
  const std::string& lastError() const { return last_error_; }
  std::size_t fixCount() const { return track_.size(); }
  double travelM() const { return travel_m_; }
  double turnDeg() const;  // spread of the (unwrapped) heading so far

 private:
  core::Status registerNow();

  std::vector<io::GpsSample> osm_route_;
  GpsRouteOptions options_;
  std::vector<io::GpsSample> track_;
  std::vector<core::Pose3> poses_;
  std::vector<double> stamps_;
  double travel_m_ = 0.0;
  double yaw_ = 0.0, yaw_min_ = 0.0, yaw_max_ = 0.0;  // unwrapped heading [rad]
  std::size_t fixes_at_last_ = 0;
  std::shared_ptr<const core::Path> route_;
  double residual_m_;
  std::string last_error_;
};

}  // namespace orfield::ros1
