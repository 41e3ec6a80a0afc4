#include "orfield/observe/bev_raster.hpp"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace orfield::observe {

core::Status BevParams::validate() const {
  ORFIELD_RETURN_IF_ERROR(geometry.validate().withContext("bev.geometry"));
  if (!std::isfinite(sensor_height_m) || std::abs(sensor_height_m) > 10.0) {
    return core::invalidArgument("bev.sensor_height_m = " + std::to_string(sensor_height_m) +
                                 " must be within [-10, 10] m");
  }
  if (!(z_max_m > z_min_m) || !std::isfinite(z_min_m) || !std::isfinite(z_max_m)) {
    return core::invalidArgument("bev.z_min_m = " + std::to_string(z_min_m) + ", z_max_m = " +
                                 std::to_string(z_max_m) + ": need finite z_min_m < z_max_m");
  }
  if (density_saturation < 2) {
    return core::invalidArgument("bev.density_saturation = " + std::to_string(density_saturation) +
                                 " must be >= 2");
  }
  return core::Status::ok();
}

namespace {

// Cell of a point, or -1 when it lies outside the grid or the height window; *h gets the
// normalised height.
struct Binner {
  explicit Binner(const BevParams& p)
      : inv_res(1.0f / static_cast<float>(p.geometry.resolution_m)),
        front(static_cast<float>(p.geometry.front_m)),
        left(static_cast<float>(p.geometry.left_m)),
        lift(static_cast<float>(p.sensor_height_m)),
        zmin(static_cast<float>(p.z_min_m)),
        zmax(static_cast<float>(p.z_max_m)),
        inv_dz(1.0f / static_cast<float>(p.z_max_m - p.z_min_m)),
        rows(p.geometry.rows),
        cols(p.geometry.cols),
        frows(static_cast<float>(p.geometry.rows)),
        fcols(static_cast<float>(p.geometry.cols)) {}

  int operator()(const core::PointXYZI& pt, float* h) const {
    const float z = pt.z + lift;
    if (!(z >= zmin && z <= zmax)) return -1;  // also rejects NaN
    const float r = (front - pt.x) * inv_res;
    const float c = (left - pt.y) * inv_res;
    // Compared as floats before the cast: a point at 1e30 m or inf (and NaN) never reaches the
    // float-to-int conversion, which is undefined out of int's range.
    if (!(r >= 0.f && c >= 0.f && r < frows && c < fcols)) return -1;
    const int ri = static_cast<int>(r), ci = static_cast<int>(c);
    *h = (z - zmin) * inv_dz;
    return ri * cols + ci;
  }

  float inv_res, front, left, lift, zmin, zmax, inv_dz;
  int rows, cols;
  float frows, fcols;
};

bool finitePoint(const core::PointXYZI& pt) {
  return std::isfinite(pt.x) && std::isfinite(pt.y) && std::isfinite(pt.z) &&
         std::isfinite(pt.intensity);
}

}  // namespace

BevGrid rasterizeBev(const core::PointCloud& cloud, const BevParams& params, BevDrops* drops) {
  BevGrid bev(params.geometry, {0.f, 0.f, 0.f});
  const std::size_t n = params.geometry.cellCount();
  std::vector<std::uint32_t> count(n, 0);
  auto* out = bev.data();
  const Binner bin(params);
  BevDrops local;
  for (const core::PointXYZI& pt : cloud.points) {
    if (!finitePoint(pt)) {
      ++local.non_finite;
      continue;
    }
    float h = 0.f;
    const int k = bin(pt, &h);
    if (k < 0) {
      ++local.outside;
      continue;
    }
    ++count[k];
    out[k][0] += pt.intensity;
    if (h > out[k][1]) out[k][1] = h;
  }
  const float inv_log_sat = 1.0f / std::log(static_cast<float>(params.density_saturation));
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t c = count[k];
    if (c == 0) continue;
    out[k][0] /= static_cast<float>(c);
    out[k][2] = std::min(1.0f, std::log(static_cast<float>(c) + 1.0f) * inv_log_sat);
  }
  if (drops) *drops = local;
  return bev;
}

core::Grid<std::uint16_t> rasterizeLabels(const core::PointCloud& cloud, const BevParams& params) {
  core::Grid<std::uint16_t> labels(params.geometry, 0);
  if (cloud.labels.size() != cloud.points.size()) return labels;
  std::vector<float> top(params.geometry.cellCount(), -1.f);
  const Binner bin(params);
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    float h = 0.f;
    const int k = bin(cloud.points[i], &h);
    if (k < 0 || h < top[k]) continue;
    top[k] = h;
    labels.data()[k] = core::PointCloud::semanticClass(cloud.labels[i]);
  }
  return labels;
}

}  // namespace orfield::observe
