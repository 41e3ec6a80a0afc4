// GPS CSVs of shared/data/kitti/gps: `time_s,lat_deg,lon_deg,alt_m,extra` per line. The track
// files (kitti_NN.csv) carry UNIX times; the route files (kitti_NN_hmi.csv) carry 0 as time and
// list the OSM route's vertices in driving order.
#pragma once

#include <filesystem>
#include <vector>

#include "orfield/core/expected.hpp"
#include "orfield/export.hpp"

namespace orfield::io {

struct GpsSample {
  double time_s = 0.0;
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  double alt_m = 0.0;
};

// Every line parsed; lat outside [-90, 90], lon outside [-180, 180], a short or non-numeric line
// is an error naming file, line and value. An empty file is an error.
ORFIELD_API core::Expected<std::vector<GpsSample>> readGpsCsv(const std::filesystem::path& file);

}  // namespace orfield::io
