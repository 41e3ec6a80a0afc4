// Free space: the BEV cells the vehicle may drive on (1) or not (0). Two sources behind one
// interface: from semantic labels (drivable classes, the paper's padding and small-region
// cleaning) and geometric (per-cell lowest/highest point, robust ground plane, height-step and
// slope tests, the same padding and cleaning).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "orfield/core/expected.hpp"
#include "orfield/core/point_cloud.hpp"
#include "orfield/core/typed_grid.hpp"
#include "orfield/export.hpp"
#include "orfield/observe/bev_raster.hpp"

namespace orfield::observe {

using Mask = core::Grid<std::uint8_t>;

struct ORFIELD_API LabelFreeSpaceParams {
  std::vector<std::uint16_t> drivable = {40, 44, 60};  // SemanticKITTI road, parking, marking
  std::uint16_t pad_label = 40;   // unlabelled cells near the ego become this (paper: road)
  int ego_pad_radius_cells = 20;  // paper: 20 cells (3.2 m)
  int fill_radius_cells = 10;     // unlabelled cells take the nearest label within this
  int min_region_cells = 40;      // smaller 4-connected same-label regions are erased
  bool connected_to_ego = true;   // keep only the drivable region that holds the ego cell

  core::Status validate() const;
};

// The paper's padding (§1.4), restricted to drivable classes (fix of its "ego-cell class").
ORFIELD_API core::Grid<std::uint16_t> padLabels(const core::Grid<std::uint16_t>& labels,
                                                const LabelFreeSpaceParams& params);
ORFIELD_API Mask freeSpaceFromLabels(const core::Grid<std::uint16_t>& labels,
                                     const LabelFreeSpaceParams& params);

struct ORFIELD_API GeometricFreeSpaceParams {
  double plane_distance_m = 0.06;   // ground-fit band: cells within [-2, +1] x this (x 1.5 at
                                    // the start) of the plane fit it; below the curb height
  int plane_iterations = 3;         // ground-fit iterations (at most 8 are used)
  double plane_radius_m = 20.0;     // cells within this radius fit the plane
  int plane_max_points = 3000;      // cells per fit iteration (a stride subsamples)
  double obstacle_height_m = 0.25;  // a point this far above the ground blocks its cell
  double clearance_m = 2.0;         // points higher than this (trees, signs) are ignored
  double max_step_m = 0.12;         // lowest point above the ground / step to a neighbour /
                                    // step inside a cell still drivable (curbs 0.15 m)
  double max_slope_deg = 15.0;      // ground slope allowed over +-2 cells
  int close_radius_cells = 2;       // unused (the fill closes the scan-line gaps); kept for
                                    // source compatibility
  int fill_radius_cells = 10;       // unobserved cells take the nearest observed class within
                                    // this, twice (as the label padding's 10 cells)
  int ego_pad_radius_cells = 20;    // unobserved cells this close are ground (as the label
                                    // padding's 20 cells; the lowest beam meets the ground
                                    // about 4 m out)
  bool connected_to_ego = true;

  core::Status validate() const;
};

// Ground segmentation on the point cloud, then the BEV of ground cells (grid of `bev`): per
// cell the lowest and highest point (window [z_min_m, z_max_m] above the sensor's ground), a
// ground plane fitted to the lowest points, classes obstacle / raised / ground by the height,
// step and slope tests, the label padding (ego pad, fill from the nearest observed class,
// regions < 40 cells cleaned) and the ground region of the ego. One core; the scratch buffers
// are kept per thread.
ORFIELD_API core::Expected<Mask> geometricFreeSpace(const core::PointCloud& cloud,
                                                    const BevParams& bev,
                                                    const GeometricFreeSpaceParams& params);

// Intersection over union of the 1-cells of two masks of the same geometry (1 if both empty).
ORFIELD_API double maskIoU(const Mask& a, const Mask& b);

// Keeps the component of `mask` (4-connected) that holds `seed`, or the component nearest to it
// when the seed cell is not free.
ORFIELD_API Mask componentNear(const Mask& mask, core::CellIndex seed);

}  // namespace orfield::observe
