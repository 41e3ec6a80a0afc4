// Geometric free space: the only file of the framework that uses PCL (RANSAC ground plane).
#include <pcl/ModelCoefficients.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <cmath>
#include <limits>
#include <string>

#include "orfield/observe/distance_transform.hpp"
#include "orfield/observe/free_space.hpp"

namespace orfield::observe {

core::Status GeometricFreeSpaceParams::validate() const {
  auto bad = [](const char* name, double v, const char* range) {
    return core::invalidArgument(std::string("free_space.") + name + " = " + std::to_string(v) +
                                 " must be " + range);
  };
  if (!(plane_distance_m > 0.0 && plane_distance_m < 2.0)) {
    return bad("plane_distance_m", plane_distance_m, "in (0, 2) m");
  }
  if (plane_iterations < 1 || plane_iterations > 10000) {
    return bad("plane_iterations", plane_iterations, "within [1, 10000]");
  }
  if (!(plane_radius_m > 1.0)) return bad("plane_radius_m", plane_radius_m, "> 1 m");
  if (plane_max_points < 10) return bad("plane_max_points", plane_max_points, ">= 10");
  if (!(obstacle_height_m > 0.0 && obstacle_height_m < clearance_m)) {
    return bad("obstacle_height_m", obstacle_height_m, "in (0, clearance_m) m");
  }
  if (!(max_step_m > 0.0)) return bad("max_step_m", max_step_m, "> 0 m");
  if (!(max_slope_deg > 0.0 && max_slope_deg < 90.0)) {
    return bad("max_slope_deg", max_slope_deg, "in (0, 90) deg");
  }
  if (close_radius_cells < 0 || close_radius_cells > 50) {
    return bad("close_radius_cells", close_radius_cells, "within [0, 50]");
  }
  if (ego_pad_radius_cells < 0) return bad("ego_pad_radius_cells", ego_pad_radius_cells, ">= 0");
  if (fill_radius_cells < 0 || fill_radius_cells > 100) {
    return bad("fill_radius_cells", fill_radius_cells, "within [0, 100]");
  }
  return core::Status::ok();
}

namespace {

// Ground plane z = a x + b y + c in the lifted sensor frame; falls back to z = 0 (the sensor
// height) when RANSAC finds nothing usable.
struct Plane {
  double a = 0.0, b = 0.0, c = 0.0;
  double height(double x, double y) const { return a * x + b * y + c; }
};

Plane fitGround(const core::PointCloud& cloud, double lift, const GeometricFreeSpaceParams& p) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr pts(new pcl::PointCloud<pcl::PointXYZ>);
  const double r2 = p.plane_radius_m * p.plane_radius_m;
  std::size_t candidates = 0;
  for (const auto& q : cloud.points) {
    const double z = q.z + lift;
    if (q.x * q.x + q.y * q.y <= r2 && std::abs(z) < 1.0) ++candidates;
  }
  const std::size_t stride = std::max<std::size_t>(1, candidates / p.plane_max_points);
  std::size_t i = 0;
  for (const auto& q : cloud.points) {
    const double z = q.z + lift;
    if (!(q.x * q.x + q.y * q.y <= r2 && std::abs(z) < 1.0)) continue;
    if (i++ % stride == 0) pts->push_back({q.x, q.y, static_cast<float>(z)});
  }
  Plane plane;
  if (pts->size() < 50) return plane;
  pcl::SACSegmentation<pcl::PointXYZ> seg;
  seg.setOptimizeCoefficients(true);
  seg.setModelType(pcl::SACMODEL_PERPENDICULAR_PLANE);
  seg.setAxis(Eigen::Vector3f::UnitZ());
  seg.setEpsAngle(15.0 * M_PI / 180.0);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setDistanceThreshold(p.plane_distance_m);
  seg.setMaxIterations(p.plane_iterations);
  seg.setInputCloud(pts);
  pcl::PointIndices inliers;
  pcl::ModelCoefficients coeff;
  seg.segment(inliers, coeff);
  if (coeff.values.size() != 4 || inliers.indices.size() < 30) return plane;
  const double nz = coeff.values[2];
  if (std::abs(nz) < 0.8) return plane;
  plane.a = -coeff.values[0] / nz;
  plane.b = -coeff.values[1] / nz;
  plane.c = -coeff.values[3] / nz;
  return plane;
}

}  // namespace

core::Expected<Mask> geometricFreeSpace(const core::PointCloud& cloud, const BevParams& bev,
                                        const GeometricFreeSpaceParams& p) {
  ORFIELD_RETURN_IF_ERROR(bev.validate());
  ORFIELD_RETURN_IF_ERROR(p.validate());
  const core::GridGeometry& g = bev.geometry;
  const double lift = bev.sensor_height_m;
  const Plane plane = fitGround(cloud, lift, p);

  // Per cell: lowest and highest point above the plane (below the clearance), and the mean
  // height of the near-ground points.
  const std::size_t n = g.cellCount();
  const float inf = std::numeric_limits<float>::infinity();
  std::vector<float> lo(n, inf), hi(n, -inf), gsum(n, 0.f);
  std::vector<std::uint16_t> gcount(n, 0);
  const float inv_res = static_cast<float>(1.0 / g.resolution_m);
  for (const auto& q : cloud.points) {
    if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z)) continue;
    const float rr = (static_cast<float>(g.front_m) - q.x) * inv_res;
    const float cc = (static_cast<float>(g.left_m) - q.y) * inv_res;
    if (!(rr >= 0.f && cc >= 0.f) || rr >= g.rows || cc >= g.cols) continue;
    const std::size_t k = static_cast<std::size_t>(rr) * g.cols + static_cast<std::size_t>(cc);
    const float h = static_cast<float>(q.z + lift - plane.height(q.x, q.y));
    if (h > p.clearance_m) continue;
    lo[k] = std::min(lo[k], h);
    hi[k] = std::max(hi[k], h);
    if (h < p.obstacle_height_m) {
      gsum[k] += h;
      if (gcount[k] < 65535) ++gcount[k];
    }
  }
  Mask ground(g, 0), obstacle(g, 0);
  for (std::size_t k = 0; k < n; ++k) {
    if (hi[k] == -inf) continue;
    if (hi[k] >= p.obstacle_height_m || hi[k] - lo[k] > p.max_step_m ||
        std::abs(lo[k]) > p.obstacle_height_m) {
      obstacle.data()[k] = 1;
    } else {
      ground.data()[k] = 1;
    }
  }
  // Height-step / slope test between 8-neighbouring ground cells: both sides of a curb go.
  const double max_dh =
      std::max(p.max_step_m, g.resolution_m * std::tan(p.max_slope_deg * M_PI / 180.0));
  Mask step(g, 0);
  for (int r = 0; r < g.rows; ++r) {
    for (int c = 0; c < g.cols; ++c) {
      const std::size_t k = static_cast<std::size_t>(r) * g.cols + c;
      if (!ground.data()[k]) continue;
      const float hk = gsum[k] / std::max<float>(1.f, gcount[k]);
      static constexpr int kHalf[4][2] = {
          {0, 1}, {1, -1}, {1, 0}, {1, 1}};  // the other half is symmetric
      for (const auto& d : kHalf) {
        const int nr = r + d[0], nc = c + d[1];
        if (nr >= g.rows || nc < 0 || nc >= g.cols) continue;
        const std::size_t nk = static_cast<std::size_t>(nr) * g.cols + nc;
        if (!ground.data()[nk]) continue;
        const float hn = gsum[nk] / std::max<float>(1.f, gcount[nk]);
        if (std::abs(hn - hk) > max_dh) step.data()[k] = step.data()[nk] = 1;
      }
    }
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (step.data()[k]) ground.data()[k] = 0, obstacle.data()[k] = 1;
  }
  // Closing of the ground cells over unobserved cells (scan-line gaps), never over obstacles.
  Mask free = ground;
  if (p.close_radius_cells > 0) {
    const float rad = static_cast<float>(p.close_radius_cells) + 0.01f;
    Mask not_ground(g, 0);
    for (std::size_t k = 0; k < n; ++k) not_ground.data()[k] = ground.data()[k] ? 0 : 1;
    // On non-ground cells: the distance to the nearest ground cell.
    const core::Grid<float> d_ground = maskDistance(not_ground);
    Mask dilated(g, 0);
    for (std::size_t k = 0; k < n; ++k) {
      dilated.data()[k] = (ground.data()[k] || d_ground.data()[k] <= rad) ? 1 : 0;
    }
    // Erosion of the dilation: on dilated cells, the distance to the nearest non-dilated one.
    const core::Grid<float> d_out = maskDistance(dilated);
    for (std::size_t k = 0; k < n; ++k) {
      if (!obstacle.data()[k] && dilated.data()[k] && d_out.data()[k] > rad) free.data()[k] = 1;
    }
  }
  // Unobserved cells (scan-line gaps, far range) take the class of the nearest observed cell
  // within fill_radius_cells, like the label padding does for unlabelled cells.
  if (p.fill_radius_cells > 0) {
    Mask unobserved(g, 0);
    for (std::size_t k = 0; k < n; ++k) {
      unobserved.data()[k] = (ground.data()[k] || obstacle.data()[k]) ? 0 : 1;
    }
    core::Grid<std::int32_t> nearest;
    const core::Grid<float> d = maskDistance(unobserved, &nearest);
    const float rad = static_cast<float>(p.fill_radius_cells) + 0.01f;
    for (std::size_t k = 0; k < n; ++k) {
      const std::int32_t q = nearest.data()[k];
      if (unobserved.data()[k] && q >= 0 && d.data()[k] <= rad && ground.data()[q])
        free.data()[k] = 1;
    }
  }
  const core::CellIndex ego = g.egoCell();
  const int pr = p.ego_pad_radius_cells;
  for (int r = ego.row - pr; r <= ego.row + pr; ++r) {
    for (int c = ego.col - pr; c <= ego.col + pr; ++c) {
      if (!g.contains({r, c}) ||
          (r - ego.row) * (r - ego.row) + (c - ego.col) * (c - ego.col) > pr * pr) {
        continue;
      }
      if (!obstacle.at(r, c)) free.at(r, c) = 1;
    }
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (obstacle.data()[k]) free.data()[k] = 0;
  }
  if (!p.connected_to_ego) return free;
  return componentNear(free, ego);
}

}  // namespace orfield::observe
