// Scan statistics for the realism check: points per scan, per HDL-64E ring (nearest datasheet
// elevation), a range histogram [m], the ground fraction (points 1.73 m +- 0.25 m below the
// sensor within 30 m) and an intensity histogram (10 bins over [0, 1]); and the distance between
// two histograms (total variation, 0 = equal, 1 = disjoint).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "orfield/core/point_cloud.hpp"
#include "orfield/export.hpp"

namespace orfield::sim {

struct ScanStats {
  double points = 0.0;
  std::vector<double> ring_fraction;   // 64 entries, sum 1
  std::vector<double> range_fraction;  // bins: 0-10, 10-20, 20-40, 40-80, 80+ m
  double ground_fraction = 0.0;
  std::vector<double> intensity_fraction;  // 10 bins
  double upper_block_fraction = 0.0;       // rings 0-31 (elevation > -8.6 deg)
};

ORFIELD_API ScanStats computeScanStats(const core::PointCloud& cloud, double mount_height_m = 1.73);
// Mean of several scans' statistics.
ORFIELD_API ScanStats meanStats(const std::vector<ScanStats>& stats);
ORFIELD_API double totalVariation(const std::vector<double>& a, const std::vector<double>& b);
// A Markdown table of sim vs real.
ORFIELD_API std::string realismReport(const ScanStats& sim, const ScanStats& real);

}  // namespace orfield::sim
