// BEV rasterisation: a LiDAR scan (sensor frame, metres) becomes three per-cell features on a
// core::GridGeometry: mean intensity, max height normalised over [z_min_m, z_max_m] above the
// ground (sensor height added) and point density min(1, ln(c + 1) / ln(saturation)), each 0..1.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "orfield/core/grid.hpp"
#include "orfield/core/point_cloud.hpp"
#include "orfield/core/status.hpp"
#include "orfield/core/typed_grid.hpp"
#include "orfield/export.hpp"

namespace orfield::observe {

using BevGrid = core::Grid<std::array<float, 3>>;

struct ORFIELD_API BevParams {
  core::GridGeometry geometry;    // default: +-32 m at 0.16 m (400 x 400), ego at the centre
  double sensor_height_m = 1.73;  // added to z so that the ground is near 0 (KITTI: 1.73 m)
  double z_min_m = -2.5;          // height window above the ground [m]
  double z_max_m = 3.5;
  int density_saturation = 64;  // density = min(1, ln(c + 1) / ln(density_saturation))

  core::Status validate() const;
};

// Points rasterizeBev() left out.
struct BevDrops {
  std::size_t non_finite = 0;  // a NaN or inf coordinate or intensity
  std::size_t outside = 0;     // outside the grid or the height window
};

// Mean intensity, max normalised height and density per cell. Non-finite points and points
// outside the grid or the height window are dropped (and counted in *drops when given); empty
// cells are all zero.
ORFIELD_API BevGrid rasterizeBev(const core::PointCloud& cloud, const BevParams& params,
                                 BevDrops* drops = nullptr);

// Per-cell semantic class (lower 16 bits of the label) of the highest point in the window;
// 0 where there is no point. The cloud must carry labels (else the grid is all zero).
ORFIELD_API core::Grid<std::uint16_t> rasterizeLabels(const core::PointCloud& cloud,
                                                      const BevParams& params);

}  // namespace orfield::observe
