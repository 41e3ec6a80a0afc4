#include "orfield/geo/enu.hpp"

#include <GeographicLib/LocalCartesian.hpp>
#include <cmath>
#include <string>

namespace orfield::geo {

struct LocalEnu::Impl {
  GeographicLib::LocalCartesian lc;
};

core::Status checkLatLon(double lat_deg, double lon_deg, const std::string& what) {
  if (!std::isfinite(lat_deg) || lat_deg < -90.0 || lat_deg > 90.0) {
    return core::invalidArgument(what + ": latitude " + std::to_string(lat_deg) +
                                 " deg is outside [-90, 90]");
  }
  if (!std::isfinite(lon_deg) || lon_deg < -180.0 || lon_deg > 180.0) {
    return core::invalidArgument(what + ": longitude " + std::to_string(lon_deg) +
                                 " deg is outside [-180, 180]");
  }
  return core::Status::ok();
}

core::Expected<LocalEnu> LocalEnu::create(double lat_deg, double lon_deg, double alt_m) {
  ORFIELD_RETURN_IF_ERROR(checkLatLon(lat_deg, lon_deg, "ENU anchor"));
  if (!std::isfinite(alt_m)) return core::invalidArgument("ENU anchor: altitude is not finite");
  LocalEnu enu;
  auto impl = std::make_shared<Impl>();
  impl->lc.Reset(lat_deg, lon_deg, alt_m);
  enu.impl_ = impl;
  enu.lat_ = lat_deg;
  enu.lon_ = lon_deg;
  return enu;
}

Eigen::Vector3d LocalEnu::forward(double lat_deg, double lon_deg, double alt_m) const {
  double x = 0, y = 0, z = 0;
  impl_->lc.Forward(lat_deg, lon_deg, alt_m, x, y, z);
  return {x, y, z};
}

Eigen::Vector3d LocalEnu::reverse(double x_m, double y_m, double z_m) const {
  double lat = 0, lon = 0, h = 0;
  impl_->lc.Reverse(x_m, y_m, z_m, lat, lon, h);
  return {lat, lon, h};
}

}  // namespace orfield::geo
