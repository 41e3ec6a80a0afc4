// LocalEnu: a local east-north-up frame anchored at a WGS-84 latitude/longitude (degrees),
// through GeographicLib's LocalCartesian. x = east, y = north, z = up, metres; the map frame of
// every OSM and GPS input (REP-105).
#pragma once

#include <Eigen/Core>
#include <memory>

#include "orfield/core/expected.hpp"
#include "orfield/export.hpp"

namespace orfield::geo {

class ORFIELD_API LocalEnu {
 public:
  // Latitude in [-90, 90], longitude in [-180, 180]; anything else is an error naming the value.
  static core::Expected<LocalEnu> create(double lat_deg, double lon_deg, double alt_m = 0.0);

  // ENU metres of a geodetic point (altitude 0 unless given).
  Eigen::Vector3d forward(double lat_deg, double lon_deg, double alt_m = 0.0) const;
  Eigen::Vector2d toXY(double lat_deg, double lon_deg) const {
    return forward(lat_deg, lon_deg).head<2>();
  }
  // Geodetic point (lat, lon, alt) of ENU metres.
  Eigen::Vector3d reverse(double x_m, double y_m, double z_m = 0.0) const;

  double latDeg() const { return lat_; }
  double lonDeg() const { return lon_; }

 private:
  struct Impl;
  std::shared_ptr<const Impl> impl_;
  double lat_ = 0.0;
  double lon_ = 0.0;
};

// Ok when lat/lon are inside the WGS-84 ranges; the error names `what` and the value.
ORFIELD_API core::Status checkLatLon(double lat_deg, double lon_deg, const std::string& what);

}  // namespace orfield::geo
