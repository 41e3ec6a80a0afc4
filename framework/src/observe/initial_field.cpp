#include "orfield/observe/initial_field.hpp"

#include <algorithm>
#include <cmath>

#include "orfield/observe/distance_transform.hpp"

namespace orfield::observe {

namespace {

std::vector<core::CellIndex> seedCells(const std::vector<Eigen::Vector2d>& points,
                                       const core::GridGeometry& g) {
  std::vector<core::CellIndex> cells;
  cells.reserve(points.size());
  for (const Eigen::Vector2d& p : points) cells.push_back(g.cellOf(p));
  return cells;
}

}  // namespace

void initialFieldFromCurve(const SampledCurve& curve, const core::GridGeometry& geometry,
                           const InitialFieldParams& params, core::OrField* field,
                           core::Grid<float>* distance) {
  if (field) *field = core::OrField(geometry);
  if (distance) *distance = core::Grid<float>(geometry, 0.f);
  if (curve.empty()) return;
  const NearestSeed ns = nearestSeedTransform(geometry, seedCells(curve.points, geometry));
  const float inv_half = 2.f / static_cast<float>(std::min(geometry.rows, geometry.cols));
  const std::size_t n = geometry.cellCount();
  for (std::size_t k = 0; k < n; ++k) {
    const std::int32_t s = ns.nearest.data()[k];
    if (s < 0) continue;
    if (field) field->vectors().data()[k] = curve.tangents[s].cast<float>();
    if (distance) {
      float d = 1.f - ns.distance.data()[k] * inv_half;
      if (params.clip_distance) d = std::clamp(d, 0.f, 1.f);
      distance->data()[k] = d;
    }
  }
}

core::OrField nearestSegmentField(const core::Path& route, const core::GridGeometry& geometry) {
  core::OrField field(geometry);
  // Dense samples along every segment (half a cell apart) carry that segment's direction.
  std::vector<core::CellIndex> seeds;
  std::vector<Eigen::Vector2f> dirs;
  const double step = 0.5 * geometry.resolution_m;
  for (std::size_t i = 1; i < route.points.size(); ++i) {
    const Eigen::Vector2d a = route.points[i - 1], b = route.points[i];
    const double len = (b - a).norm();
    if (!(len > 1e-9) || !std::isfinite(len)) continue;
    const Eigen::Vector2f d = ((b - a) / len).cast<float>();
    const int steps = std::max(1, static_cast<int>(std::ceil(len / step)));
    for (int k = 0; k <= steps; ++k) {
      seeds.push_back(geometry.cellOf(a + (b - a) * (static_cast<double>(k) / steps)));
      dirs.push_back(d);
    }
  }
  if (seeds.empty()) return field;
  const NearestSeed ns = nearestSeedTransform(geometry, seeds);
  for (std::size_t k = 0; k < geometry.cellCount(); ++k) {
    const std::int32_t s = ns.nearest.data()[k];
    if (s >= 0) field.vectors().data()[k] = dirs[s];
  }
  return field;
}

}  // namespace orfield::observe
