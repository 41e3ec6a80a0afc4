#include "orfield/observe/training_labels.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "orfield/observe/components.hpp"
#include "orfield/observe/curve.hpp"
#include "orfield/observe/distance_transform.hpp"
#include "orfield/observe/field_builders.hpp"
#include "orfield/observe/grid_dijkstra.hpp"
#include "orfield/observe/initial_field.hpp"
#include "orfield/observe/route_window.hpp"

namespace orfield::observe {

core::Status TrainingLabelParams::validate() const {
  auto prob = [](const char* name, double v) {
    return (v >= 0.0 && v <= 1.0) ? core::Status::ok()
                                  : core::invalidArgument(std::string("labels.") + name + " = " +
                                                          std::to_string(v) + " must be in [0, 1]");
  };
  ORFIELD_RETURN_IF_ERROR(prob("p_augment", p_augment));
  ORFIELD_RETURN_IF_ERROR(prob("p_rotate", p_rotate));
  ORFIELD_RETURN_IF_ERROR(prob("p_flip", p_flip));
  ORFIELD_RETURN_IF_ERROR(prob("p_dropout", p_dropout));
  ORFIELD_RETURN_IF_ERROR(prob("dropout_fraction", dropout_fraction));
  if (border_cells < 0 || major_blind_cells < 1 || min_frontier_cells < 1) {
    return core::invalidArgument(
        "labels.border_cells >= 0, major_blind_cells >= 1 and "
        "min_frontier_cells >= 1 are required");
  }
  if (!(route_rdp_m > 0.0 && route_rdp_m <= 10.0)) {
    return core::invalidArgument("labels.route_rdp_m = " + std::to_string(route_rdp_m) +
                                 " must be in (0, 10] m");
  }
  if (!(route_decimation_m >= 0.0 && route_decimation_m <= 100.0) ||
      !(route_jitter_m >= 0.0 && route_jitter_m <= 10.0)) {
    return core::invalidArgument(
        "labels.route_decimation_m = " + std::to_string(route_decimation_m) +
        " must be in [0, 100] m and " +
        "labels.route_jitter_m = " + std::to_string(route_jitter_m) + " in [0, 10] m");
  }
  if (!(min_route_m >= 0.0) || !(shift_m >= 0.0) || !(rotation_noise_deg >= 0.0)) {
    return core::invalidArgument(
        "labels.min_route_m, shift_m and rotation_noise_deg "
        "must be >= 0");
  }
  return curve.validate();
}

core::Grid<std::int32_t> frontierClusters(const core::Grid<std::uint8_t>& free,
                                          const core::Grid<std::uint8_t>& blind,
                                          const TrainingLabelParams& p, int* count,
                                          core::Grid<float>* free_distance) {
  const core::GridGeometry& g = free.geometry();
  std::vector<int> blind_sizes;
  const core::Grid<std::int32_t> blind_ids = labelComponents(blind, false, &blind_sizes);
  thread_local core::Grid<std::int32_t> tls_nearest;  // storage kept between calls
  core::Grid<std::int32_t>& nearest = tls_nearest;
  core::Grid<float> distance = maskDistance(free, &nearest);  // and the nearest non-free cell
  if (free_distance != nullptr) *free_distance = std::move(distance);
  core::Grid<std::uint8_t> frontier(g, 0);
  for (int r = 0; r < g.rows; ++r) {
    for (int c = 0; c < g.cols; ++c) {
      const std::size_t k = g.linearIndex({r, c});
      if (!free.data()[k]) continue;
      const bool border = r < p.border_cells || c < p.border_cells ||
                          r >= g.rows - p.border_cells || c >= g.cols - p.border_cells;
      const std::int32_t n = nearest.data()[k];
      const bool polluted = n >= 0 && blind_ids.data()[n] > 0 &&
                            blind_sizes[blind_ids.data()[n]] >= p.major_blind_cells;
      frontier.data()[k] = (border || polluted) ? 1 : 0;
    }
  }
  std::vector<int> sizes;
  core::Grid<std::int32_t> ids = labelComponents(frontier, false, &sizes);
  std::vector<std::int32_t> remap(sizes.size(), 0);
  int next = 0;
  for (std::size_t i = 1; i < sizes.size(); ++i) {
    if (sizes[i] >= p.min_frontier_cells) remap[i] = ++next;
  }
  for (auto& v : ids.values()) v = remap[v];
  if (count) *count = next;
  return ids;
}

namespace {

// Inverse warp: output cell centre -> source cell (nearest), about the grid centre, with
// rotation `theta` (body frame, counter-clockwise) and an optional left/right mirror.
struct Warp {
  double theta = 0.0;
  bool flip = false;
  // Body-frame map of the augmentation: p_out = R * F * p_in.
  Eigen::Vector2d forward(const Eigen::Vector2d& p) const {
    const Eigen::Vector2d q(p.x(), flip ? -p.y() : p.y());
    return Eigen::Rotation2Dd(theta) * q;
  }
  Eigen::Vector2d inverse(const Eigen::Vector2d& p) const {
    const Eigen::Vector2d q = Eigen::Rotation2Dd(-theta) * p;
    return {q.x(), flip ? -q.y() : q.y()};
  }
  bool identity() const { return theta == 0.0 && !flip; }
};

// For every output cell, the linear index of the source cell it takes (-1: outside the grid).
void warpSources(const core::GridGeometry& g, const Warp& w, std::vector<std::int32_t>* src) {
  src->resize(g.cellCount());
  std::int32_t* out = src->data();
  for (int r = 0; r < g.rows; ++r) {
    for (int c = 0; c < g.cols; ++c, ++out) {
      if (w.identity()) {
        *out = r * g.cols + c;
        continue;
      }
      const core::CellIndex s = g.cellOf(w.inverse(g.centreOf({r, c})));
      *out = g.contains(s) ? static_cast<std::int32_t>(g.linearIndex(s)) : -1;
    }
  }
}

// The cell of `cells` nearest their centroid (a frontier cluster's representative).
core::CellIndex nearestToCentroid(const std::vector<core::CellIndex>& cells) {
  Eigen::Vector2d m = Eigen::Vector2d::Zero();
  for (const auto& c : cells) m += Eigen::Vector2d(c.row, c.col);
  m /= static_cast<double>(cells.size());
  return *std::min_element(cells.begin(), cells.end(), [&](auto a, auto b) {
    return (Eigen::Vector2d(a.row, a.col) - m).squaredNorm() <
           (Eigen::Vector2d(b.row, b.col) - m).squaredNorm();
  });
}

// kRouteTangent: the search the clean route is traced in, from `target` along the middle of
// the road, as an OSM way runs: Dijkstra whose steps cost up to 1 + kEdgePenalty near an edge,
// falling to 1 at kCentreM from it, so the path neither cuts corners nor drifts diagonally
// across the road.
DijkstraResult centreSearch(const core::Grid<std::uint8_t>& free,
                            const core::Grid<float>& free_distance, core::CellIndex target) {
  constexpr double kCentreM = 3.0, kEdgePenalty = 8.0;
  const core::GridGeometry& g = free.geometry();
  core::Grid<float> cost(g, 1.f);
  const double centre_cells = kCentreM / g.resolution_m;
  for (std::size_t k = 0; k < cost.size(); ++k) {
    const double d = std::isfinite(free_distance.data()[k]) ? free_distance.data()[k] : 1e9;
    const double x = std::max(0.0, 1.0 - d / centre_cells);
    cost.data()[k] = static_cast<float>(1.0 + kEdgePenalty * x * x);
  }
  return gridDijkstra(free, {target}, &cost);
}

// Length of an 8-connected cell path in cells (1 per straight step, sqrt 2 per diagonal one).
double pathCells(const std::vector<core::CellIndex>& path) {
  double n = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const bool diagonal = path[i].row != path[i - 1].row && path[i].col != path[i - 1].col;
    n += diagonal ? M_SQRT2 : 1.0;
  }
  return n;
}

// The clean route, start to target: from the first frontier of `order` after the target
// (order[0]) whose path is longer than min_route_m. Gradient labels: the shortest 8-connected
// path; kRouteTangent: the centre route, whose search tree is kept in *tree for the label. Empty
// when no frontier qualifies.
std::vector<core::CellIndex> pickRoute(const core::Grid<std::uint8_t>& free,
                                       const core::Grid<float>& free_distance,
                                       const std::vector<core::CellIndex>& centres,
                                       const std::vector<int>& order, const TrainingLabelParams& p,
                                       DijkstraResult* tree) {
  const double res = free.geometry().resolution_m;
  const core::CellIndex target = centres[order[0]];
  if (p.field == LabelField::kRouteTangent) {
    *tree = centreSearch(free, free_distance, target);
    for (std::size_t i = 1; i < order.size(); ++i) {
      const core::CellIndex start = centres[order[i]];
      if (!tree->reached(start)) continue;
      std::vector<core::CellIndex> path = traceToSource(*tree, start);
      if (pathCells(path) * res > p.min_route_m) return path;
    }
    return {};
  }
  const DijkstraResult d = gridDijkstra(free, {target});
  for (std::size_t i = 1; i < order.size(); ++i) {
    const core::CellIndex start = centres[order[i]];
    if (d.reached(start) && d.cost.at(start) * res > p.min_route_m) return traceToSource(d, start);
  }
  return {};
}

// kRouteTangent label: inside free space every cell `tree` reached, except the target frontier's
// cells, takes the direction of the nearest segment of the clean route (driving order,
// RDP-simplified); outside, gradientField()'s field back in (backInsideGradient).
GradientField routeTangentLabel(const core::Grid<std::uint8_t>& free, const DijkstraResult& tree,
                                const std::vector<core::CellIndex>& target_cells,
                                const std::vector<core::CellIndex>& route_cells, double rdp_m) {
  const core::GridGeometry& g = free.geometry();
  GradientField label = backInsideGradient(free);
  std::vector<Eigen::Vector2d> points;
  points.reserve(route_cells.size());
  for (const core::CellIndex& c : route_cells) points.push_back(g.centreOf(c));
  core::Path simplified;
  for (std::size_t i : rdpIndices(points, rdp_m)) simplified.points.push_back(points[i]);
  const core::OrField tangent = nearestSegmentField(simplified, g);
  const Eigen::Vector2f* t = tangent.vectors().data();
  Eigen::Vector2f* f = label.field.vectors().data();
  std::uint8_t* sup = label.supervised.data();
  const float* cost = tree.cost.data();
  for (std::size_t k = 0; k < free.size(); ++k) {
    if (!free.data()[k]) continue;
    f[k] = t[k];
    sup[k] = (cost[k] < 1e30f && t[k].norm() > 0.5f) ? 1 : 0;
  }
  for (const core::CellIndex& c : target_cells) label.supervised.at(c) = 0;
  return label;
}

// The route's shape noise (TrainingLabelParams::route_decimation_m, route_jitter_m) on its
// metric points, in driving order. Draws nothing from `rng` when both are 0.
std::vector<Eigen::Vector2d> shapeNoise(const std::vector<Eigen::Vector2d>& points,
                                        const TrainingLabelParams& p, std::mt19937_64* rng) {
  if (points.size() < 2 || (p.route_decimation_m <= 0.0 && p.route_jitter_m <= 0.0)) {
    return points;
  }
  std::vector<Eigen::Vector2d> kept{points.front()};
  if (p.route_decimation_m > 0.0) {
    double since = 0.0;
    for (std::size_t i = 1; i + 1 < points.size(); ++i) {
      since += (points[i] - points[i - 1]).norm();
      if (since >= p.route_decimation_m) kept.push_back(points[i]), since = 0.0;
    }
    kept.push_back(points.back());
  } else {
    kept = points;
  }
  if (p.route_jitter_m > 0.0) {
    std::normal_distribution<double> n(0.0, p.route_jitter_m);
    for (Eigen::Vector2d& q : kept) q += Eigen::Vector2d(n(*rng), n(*rng));
  }
  return kept;
}

// Per-thread buffers kept between calls.
struct Scratch {
  std::vector<std::int32_t> warp_src;
  core::Grid<float> free_distance;
};

Scratch& scratch() {
  thread_local Scratch s;
  return s;
}

// The noisy route the sample's input is built from: the clean route's cell centres with the
// shape noise, turned and shifted as a whole (draws: shift x, shift y, rotation, then the shape
// noise), then warped like the rest of the sample.
core::Path noisyRoute(const std::vector<core::CellIndex>& route_cells, const core::GridGeometry& g,
                      const TrainingLabelParams& p, const Warp& warp, std::mt19937_64* rng) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const Eigen::Vector2d shift_m((2.0 * u01(*rng) - 1.0) * p.shift_m,
                                (2.0 * u01(*rng) - 1.0) * p.shift_m);
  const double rot = (2.0 * u01(*rng) - 1.0) * p.rotation_noise_deg * M_PI / 180.0;
  std::vector<Eigen::Vector2d> clean;
  clean.reserve(route_cells.size());
  for (const core::CellIndex& c : route_cells) clean.push_back(g.centreOf(c));
  core::Path route;
  for (const Eigen::Vector2d& c : shapeNoise(clean, p, rng)) {
    route.points.push_back(warp.forward(Eigen::Rotation2Dd(rot) * c + shift_m));
  }
  return route;
}

// The label field warped into the sample: target angle and supervision mask per output cell.
void warpLabel(const GradientField& label, const Warp& warp,
               const std::vector<std::int32_t>& warp_src, TrainingSample* s) {
  Eigen::Matrix2f f = Eigen::Matrix2f::Identity();
  if (warp.flip) f(1, 1) = -1.f;
  const Eigen::Matrix2f lin =
      Eigen::Rotation2Df(static_cast<float>(warp.theta)).toRotationMatrix() * f;
  const Eigen::Vector2f* lv = label.field.vectors().data();
  const std::uint8_t* lm = label.supervised.data();
  for (std::size_t k = 0; k < warp_src.size(); ++k) {
    const std::int32_t from = warp_src[k];
    const Eigen::Vector2f t =
        lin * (from >= 0 ? lv[from] : Eigen::Vector2f(Eigen::Vector2f::Zero()));
    s->target_angle.data()[k] = std::atan2(t.y(), t.x());
    s->mask.data()[k] = (from >= 0 && lm[from] && t.norm() > 0.5f) ? 1 : 0;
  }
}

// The BEV warped into the sample, then (augmentation) up to dropout_fraction of its cells zeroed.
void warpBev(const BevGrid& bev, const std::vector<std::int32_t>& warp_src, bool dropout,
             const TrainingLabelParams& p, std::mt19937_64* rng, TrainingSample* s) {
  s->bev = BevGrid(bev.geometry(), std::array<float, 3>{0.f, 0.f, 0.f});
  for (std::size_t k = 0; k < warp_src.size(); ++k) {
    if (warp_src[k] >= 0) s->bev.data()[k] = bev.data()[warp_src[k]];
  }
  if (!dropout) return;
  std::uniform_int_distribution<std::size_t> cell(0, s->bev.size() - 1);
  const std::size_t n =
      static_cast<std::size_t>(std::floor(static_cast<double>(cell(*rng)) * p.dropout_fraction));
  for (std::size_t i = 0; i < n; ++i) s->bev.data()[cell(*rng)] = {0.f, 0.f, 0.f};
}

// The sample's initial field and distance map from its noisy route, as inference builds them;
// zero without a route or a curve.
void initialInput(const core::GridGeometry& g, const TrainingLabelParams& p, TrainingSample* s) {
  if (s->has_route) {
    auto curve = fitCurve(s->route, p.curve);
    if (curve) {
      initialFieldFromCurve(*curve, g, p.initial, &s->initial_field, &s->distance);
      return;
    }
  }
  s->initial_field = core::OrField(g);
  s->distance = core::Grid<float>(g, 0.f);
}

}  // namespace

core::Expected<TrainingSample> makeTrainingSample(const BevGrid& bev,
                                                  const core::Grid<std::uint8_t>& free,
                                                  const core::Grid<std::uint8_t>& blind,
                                                  const TrainingLabelParams& p,
                                                  std::mt19937_64* rng) {
  ORFIELD_RETURN_IF_ERROR(p.validate());
  const core::GridGeometry& g = free.geometry();
  if (!(bev.geometry() == g) || !(blind.geometry() == g)) {
    return core::invalidArgument(
        "training sample: bev, free space and blind grids differ in geometry");
  }
  TrainingSample s;
  s.mask = core::Grid<std::uint8_t>(g, 0);
  s.target_angle = core::Grid<float>(g, 0.f);
  std::uniform_real_distribution<double> u01(0.0, 1.0);

  // Frontiers, the target one, and the first other frontier far enough along free space.
  int n_frontiers = 0;
  core::Grid<float>& free_distance = scratch().free_distance;  // reused by the label field
  const core::Grid<std::int32_t> clusters =
      frontierClusters(free, blind, p, &n_frontiers, &free_distance);
  std::vector<std::vector<core::CellIndex>> cells(n_frontiers + 1);
  for (int r = 0; r < g.rows; ++r) {
    for (int c = 0; c < g.cols; ++c) {
      if (clusters.at(r, c) > 0) cells[clusters.at(r, c)].push_back({r, c});
    }
  }
  std::vector<core::CellIndex> centres(n_frontiers + 1);  // the cell nearest each centroid
  for (int id = 1; id <= n_frontiers; ++id) centres[id] = nearestToCentroid(cells[id]);
  std::vector<int> order(n_frontiers);
  std::iota(order.begin(), order.end(), 1);
  std::shuffle(order.begin(), order.end(), *rng);
  std::vector<core::CellIndex> route_cells;
  DijkstraResult tree;  // kRouteTangent: the search the route was traced in
  const int target = n_frontiers >= 2 ? order[0] : 0;
  if (n_frontiers >= 2) route_cells = pickRoute(free, free_distance, centres, order, p, &tree);
  // The augmentation draw, then the warp as a source cell per output cell, shared by the label
  // field, its mask and the BEV.
  Warp warp;
  bool dropout = false;
  if (u01(*rng) < p.p_augment) {
    if (u01(*rng) < p.p_rotate) warp.theta = 2.0 * M_PI * u01(*rng);
    warp.flip = u01(*rng) < p.p_flip;
    dropout = u01(*rng) < p.p_dropout;
  }
  std::vector<std::int32_t>& warp_src = scratch().warp_src;
  warpSources(g, warp, &warp_src);
  if (!route_cells.empty()) {
    s.has_route = true;
    s.route = noisyRoute(route_cells, g, p, warp, rng);
    GradientFieldOptions label_options;  // the label field towards the target frontier
    label_options.free_distance = &free_distance;
    const GradientField label =
        p.field == LabelField::kRouteTangent
            ? routeTangentLabel(free, tree, cells[target], route_cells, p.route_rdp_m)
            : gradientField(free, cells[target], label_options);
    warpLabel(label, warp, warp_src, &s);
  }
  warpBev(bev, warp_src, dropout, p, rng, &s);
  initialInput(g, p, &s);
  return s;
}

}  // namespace orfield::observe
