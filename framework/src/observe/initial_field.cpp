#include "orfield/observe/initial_field.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "orfield/observe/distance_transform.hpp"

namespace orfield::observe {

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

std::vector<core::CellIndex> seedCells(const std::vector<Eigen::Vector2d>& points,
                                       const core::GridGeometry& g) {
  std::vector<core::CellIndex> cells;
  cells.reserve(points.size());
  for (const Eigen::Vector2d& p : points) cells.push_back(g.cellOf(p));
  return cells;
}

// The exact Euclidean nearest-seed transform (Felzenszwalb-Huttenlocher, two 1-D passes) for a
// few seeds, streamed row by row: pass 1 keeps one cursor per column that holds seeds (the
// nearest seed row of that column), pass 2 is the lower envelope of only those columns'
// parabolas. No grid-sized buffers; `row(r, d2, seed)` receives the squared distances and seed
// ids of grid row r. Seeds outside the grid count; farther than one grid size out they are
// clamped to that margin. This is the dense transform with its +inf columns left out: the same
// parabolas in the same order and the same float operations, hence the same results to the bit
// (ties included: the lower seed row wins in a column only when strictly nearer, and the lower
// envelope prefers the parabola found first).
class NearestSeedRows {
 public:
  template <class Row>
  void run(const core::GridGeometry& g, const std::vector<core::CellIndex>& seeds, Row row) {
    const int rows = g.rows, cols = g.cols;
    int cmin = 0, cmax = cols - 1;
    for (const auto& s : seeds) cmin = std::min(cmin, s.col), cmax = std::max(cmax, s.col);
    cmin = std::max(cmin, -cols);
    cmax = std::min(cmax, 2 * cols - 1);
    // Seeds by extended column, then row, then id.
    sorted_.clear();
    for (std::size_t i = 0; i < seeds.size(); ++i) {
      sorted_.push_back({std::clamp(seeds[i].col, cmin, cmax) - cmin,
                         std::clamp(seeds[i].row, -rows, 2 * rows - 1), static_cast<int>(i)});
    }
    std::sort(sorted_.begin(), sorted_.end());
    columns_.clear();
    for (std::size_t b = 0; b < sorted_.size();) {
      std::size_t e = b;
      while (e < sorted_.size() && sorted_[e][0] == sorted_[b][0]) ++e;
      columns_.push_back({sorted_[b][0], static_cast<int>(b), static_cast<int>(e)});
      b = e;
    }
    const std::size_t n = columns_.size();
    f_.resize(n);
    id_.resize(n);
    v_.resize(n);
    z_.resize(n + 1);
    d2_.resize(cols);
    seed_.resize(cols);
    for (int r = 0; r < rows; ++r) {
      for (std::size_t i = 0; i < n; ++i) {
        Column& c = columns_[i];
        while (c.j + 1 < c.end &&
               std::abs(sorted_[c.j + 1][1] - r) <= std::abs(sorted_[c.j][1] - r)) {
          ++c.j;
        }
        const float d = static_cast<float>(sorted_[c.j][1] - r);
        f_[i] = d * d;
        id_[i] = sorted_[c.j][2];
      }
      envelope(-cmin, cols);
      row(r, d2_.data(), seed_.data());
    }
  }

 private:
  struct Column {
    int q, begin, end, j = begin;  // extended column, its seeds [begin, end), the nearest one
  };

  // Lower envelope of the parabolas f_[i] + (x - q_i)^2, evaluated at x = x0 .. x0 + m - 1.
  void envelope(int x0, int m) {
    const int n = static_cast<int>(columns_.size());
    int k = 0;
    v_[0] = 0;
    z_[0] = -kInf;
    z_[1] = kInf;
    for (int i = 1; i < n; ++i) {
      const int q = columns_[i].q;
      float s = 0.f;
      while (true) {
        const int p = columns_[v_[k]].q;
        s = ((f_[i] + static_cast<float>(q) * q) - (f_[v_[k]] + static_cast<float>(p) * p)) /
            (2.f * static_cast<float>(q - p));
        if (s <= z_[k] && k > 0) {
          --k;
          continue;
        }
        break;
      }
      if (s <= z_[k]) {  // k == 0 and the new parabola dominates everywhere
        v_[0] = i;
        z_[0] = -kInf;
        z_[1] = kInf;
        continue;
      }
      ++k;
      v_[k] = i;
      z_[k] = s;
      z_[k + 1] = kInf;
    }
    int j = 0;
    for (int i = 0; i < m; ++i) {
      const float x = static_cast<float>(x0 + i);
      while (z_[j + 1] < x) ++j;
      const float d = x - static_cast<float>(columns_[v_[j]].q);
      d2_[i] = d * d + f_[v_[j]];
      seed_[i] = id_[v_[j]];
    }
  }

  std::vector<std::array<int, 3>> sorted_;  // (extended column, row, seed id)
  std::vector<Column> columns_;
  std::vector<float> f_, z_, d2_;
  std::vector<int> id_, v_, seed_;
};

NearestSeedRows& nearestSeedRows() {  // per thread, its buffers kept between calls
  thread_local NearestSeedRows rows;
  return rows;
}

}  // namespace

NearestSeed nearestSeedTransform(const core::GridGeometry& g,
                                 const std::vector<core::CellIndex>& seeds) {
  NearestSeed out{core::Grid<float>(g, kInf), core::Grid<std::int32_t>(g, -1)};
  if (seeds.empty()) return out;
  nearestSeedRows().run(g, seeds, [&](int r, const float* d2, const int* seed) {
    const std::size_t base = static_cast<std::size_t>(r) * g.cols;
    for (int c = 0; c < g.cols; ++c) {
      out.distance.data()[base + c] = std::sqrt(d2[c]);
      out.nearest.data()[base + c] = seed[c];
    }
  });
  return out;
}

void initialFieldFromCurve(const SampledCurve& curve, const core::GridGeometry& geometry,
                           const InitialFieldParams& params, core::OrField* field,
                           core::Grid<float>* distance) {
  if (field) *field = core::OrField(geometry);
  if (distance) *distance = core::Grid<float>(geometry, 0.f);
  if (curve.empty()) return;
  const float inv_half = 2.f / static_cast<float>(std::min(geometry.rows, geometry.cols));
  const int cols = geometry.cols;
  nearestSeedRows().run(geometry, seedCells(curve.points, geometry),
                        [&](int r, const float* d2, const int* seed) {
                          const std::size_t base = static_cast<std::size_t>(r) * cols;
                          if (field) {
                            Eigen::Vector2f* v = field->vectors().data() + base;
                            for (int c = 0; c < cols; ++c)
                              v[c] = curve.tangents[seed[c]].cast<float>();
                          }
                          if (distance) {
                            float* out = distance->data() + base;
                            for (int c = 0; c < cols; ++c) {
                              float d = 1.f - std::sqrt(d2[c]) * inv_half;
                              if (params.clip_distance) d = std::clamp(d, 0.f, 1.f);
                              out[c] = d;
                            }
                          }
                        });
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
  nearestSeedRows().run(geometry, seeds, [&](int r, const float*, const int* seed) {
    Eigen::Vector2f* v = field.vectors().data() + static_cast<std::size_t>(r) * geometry.cols;
    for (int c = 0; c < geometry.cols; ++c) v[c] = dirs[seed[c]];
  });
  return field;
}

}  // namespace orfield::observe
