// Drive report: the pictures and the summary of an `orfield drive` run, from its records
// (pipeline/records/drive_record.hpp). Per scene, coverage_<scene>.png: Coverage(r) for r = 2 to 5
// m, one curve per method, the mean over the scene's drives that ran (the paper's plot); and
// map_<scene>.png: the town's ground (or a plain background), the OSM route (dashed red), the
// reference (white), each method's trajectory of the scene's first start with its interventions
// (crosses) and the start pose (arrow), a legend and a scale bar. summary.md: the mode, per scene
// and method the mean Coverage at 2/3/4/5 m [%] and the mean Interventions per drive (the paper's
// bar chart), interventions by cause, cycle times and late cycles, and the failed drives with
// their message. Map frame (the town's ENU frame) [m]; colours are pipeline::methodColour(i) of
// the method's index in DriveReportInfo::methods.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "orfield/core/status.hpp"
#include "orfield/export.hpp"
#include "orfield/pipeline/records/drive_record.hpp"

namespace orfield::pipeline {

// An RGB raster of a town's ground, laid out as sim::Town's ground raster: row-major, cell
// (r, c) centred at origin_m + (c + 0.5, r + 0.5) cell_m, so row 0 is the southern edge.
struct SceneBackground {
  int width = 0, height = 0;  // cells
  Eigen::Vector2d origin_m = Eigen::Vector2d::Zero();
  double cell_m = 0.5;
  std::vector<std::uint8_t> rgb;  // width x height x 3
};

struct DriveReportInfo {
  std::string name;                  // the run's name (summary.md's title)
  std::vector<std::string> methods;  // method names in table and colour order; records of a
                                     // method not listed follow in order of appearance
  std::string realtime_mode;         // e.g. "real time (x1.0)", "compute time ignored (realtime
                                     // factor 0)"
  double time_limit_s = 0.0;         // per drive, simulated
  std::map<std::string, SceneBackground> backgrounds;  // by scene id; a scene without one gets a
                                                       // plain background
};

// Writes coverage_<scene>.png and map_<scene>.png for every scene of `records` (in order of
// appearance; file-safe names as pipeline::fileSafe) and summary.md into `dir`, atomically.
// A background whose rgb size does not match width x height x 3 is an error naming the scene.
ORFIELD_API core::Status writeDriveReport(const std::filesystem::path& dir,
                                          const std::vector<DriveRecord>& records,
                                          const DriveReportInfo& info);

}  // namespace orfield::pipeline
