#include "orfield/observe/distance_transform.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace orfield::observe {

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// 1-D lower envelope of parabolas f[q] + (x - q)^2 over q in [0, n), evaluated at x in
// [x0, x0 + m): out[x - x0], arg[x - x0] (index q of the minimising parabola, -1 if none).
struct Envelope {
  std::vector<int> v;
  std::vector<float> z;
  void run(const float* f, int n, int x0, int m, float* out, int* arg) {
    v.resize(n);
    z.resize(n + 1);
    int k = -1;
    for (int q = 0; q < n; ++q) {
      if (!(f[q] < kInf)) continue;
      if (k < 0) {
        k = 0;
        v[0] = q;
        z[0] = -kInf;
        z[1] = kInf;
        continue;
      }
      float s = 0.f;
      while (true) {
        const int p = v[k];
        s = ((f[q] + static_cast<float>(q) * q) - (f[p] + static_cast<float>(p) * p)) /
            (2.f * static_cast<float>(q - p));
        if (s <= z[k] && k > 0) {
          --k;
          continue;
        }
        break;
      }
      if (s <= z[k]) {  // k == 0 and the new parabola dominates everywhere
        v[0] = q;
        z[0] = -kInf;
        z[1] = kInf;
        continue;
      }
      ++k;
      v[k] = q;
      z[k] = s;
      z[k + 1] = kInf;
    }
    if (k < 0) {
      std::fill(out, out + m, kInf);
      std::fill(arg, arg + m, -1);
      return;
    }
    int j = 0;
    for (int i = 0; i < m; ++i) {
      const float x = static_cast<float>(x0 + i);
      while (z[j + 1] < x) ++j;
      const float d = x - static_cast<float>(v[j]);
      out[i] = d * d + f[v[j]];
      arg[i] = v[j];
    }
  }
};

}  // namespace

NearestSeed nearestSeedTransform(const core::GridGeometry& g,
                                 const std::vector<core::CellIndex>& seeds) {
  NearestSeed out{core::Grid<float>(g, kInf), core::Grid<std::int32_t>(g, -1)};
  if (seeds.empty()) return out;
  const int rows = g.rows, cols = g.cols;
  // Extended column range so that seeds left or right of the grid still count.
  int cmin = 0, cmax = cols - 1;
  for (const auto& s : seeds) cmin = std::min(cmin, s.col), cmax = std::max(cmax, s.col);
  cmin = std::max(cmin, -cols);
  cmax = std::min(cmax, 2 * cols - 1);
  const int ext = cmax - cmin + 1;

  // Pass 1, per extended column: squared row distance from every grid row to the nearest seed
  // of that column (seed rows may lie above or below the grid).
  std::vector<std::vector<std::pair<int, int>>> by_col(ext);  // (row, seed id)
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    const int c = std::clamp(seeds[i].col, cmin, cmax) - cmin;
    const int r = std::clamp(seeds[i].row, -rows, 2 * rows - 1);
    by_col[c].push_back({r, static_cast<int>(i)});
  }
  std::vector<float> col_d(static_cast<std::size_t>(rows) * ext, kInf);  // [row][ext col]
  std::vector<int> col_seed(static_cast<std::size_t>(rows) * ext, -1);
  for (int c = 0; c < ext; ++c) {
    auto& list = by_col[c];
    if (list.empty()) continue;
    std::sort(list.begin(), list.end());
    std::size_t j = 0;
    for (int r = 0; r < rows; ++r) {
      while (j + 1 < list.size() &&
             std::abs(list[j + 1].first - r) <= std::abs(list[j].first - r)) {
        ++j;
      }
      const float d = static_cast<float>(list[j].first - r);
      col_d[static_cast<std::size_t>(r) * ext + c] = d * d;
      col_seed[static_cast<std::size_t>(r) * ext + c] = list[j].second;
    }
  }
  // Pass 2, per grid row: lower envelope over the extended columns, evaluated on the grid's.
  Envelope env;
  std::vector<float> d2(cols);
  std::vector<int> arg(cols);
  for (int r = 0; r < rows; ++r) {
    const std::size_t base = static_cast<std::size_t>(r) * ext;
    env.run(col_d.data() + base, ext, -cmin, cols, d2.data(), arg.data());
    float* od = out.distance.data() + static_cast<std::size_t>(r) * cols;
    std::int32_t* on = out.nearest.data() + static_cast<std::size_t>(r) * cols;
    for (int c = 0; c < cols; ++c) {
      if (arg[c] < 0) continue;
      od[c] = std::sqrt(d2[c]);
      on[c] = col_seed[base + arg[c]];
    }
  }
  return out;
}

core::Grid<float> maskDistance(const core::Grid<std::uint8_t>& mask,
                               core::Grid<std::int32_t>* nearest) {
  const core::GridGeometry& g = mask.geometry();
  const int rows = g.rows, cols = g.cols;
  core::Grid<float> dist(g, kInf);
  if (nearest) *nearest = core::Grid<std::int32_t>(g, -1);
  // Pass 1 per column: distance to the nearest zero cell above or below (two sweeps).
  std::vector<float> f(static_cast<std::size_t>(rows) * cols, kInf);
  std::vector<int> frow(static_cast<std::size_t>(rows) * cols, -1);
  const std::uint8_t* m = mask.data();
  for (int c = 0; c < cols; ++c) {
    int last = -1;
    for (int r = 0; r < rows; ++r) {
      if (m[static_cast<std::size_t>(r) * cols + c] == 0) last = r;
      frow[static_cast<std::size_t>(r) * cols + c] = last;
    }
    last = -1;
    for (int r = rows - 1; r >= 0; --r) {
      const std::size_t k = static_cast<std::size_t>(r) * cols + c;
      if (m[k] == 0) last = r;
      if (last >= 0 && (frow[k] < 0 || last - r < r - frow[k])) frow[k] = last;
      if (frow[k] >= 0) {
        const float d = static_cast<float>(frow[k] - r);
        f[k] = d * d;
      }
    }
  }
  Envelope env;
  std::vector<float> d2(cols);
  std::vector<int> arg(cols);
  for (int r = 0; r < rows; ++r) {
    const std::size_t base = static_cast<std::size_t>(r) * cols;
    env.run(f.data() + base, cols, 0, cols, d2.data(), arg.data());
    for (int c = 0; c < cols; ++c) {
      if (arg[c] < 0) continue;
      dist.data()[base + c] = std::sqrt(d2[c]);
      if (nearest) {
        nearest->data()[base + c] = frow[base + arg[c]] * cols + arg[c];
      }
    }
  }
  return dist;
}

core::Grid<Eigen::Vector2f> sobel5(const core::Grid<float>& values) {
  const int rows = values.rows(), cols = values.cols();
  core::Grid<Eigen::Vector2f> out(values.geometry(), Eigen::Vector2f::Zero());
  if (rows == 0 || cols == 0) return out;
  static constexpr float kSmooth[5] = {1.f, 4.f, 6.f, 4.f, 1.f};
  static constexpr float kDeriv[5] = {-1.f, -2.f, 0.f, 2.f, 1.f};  // d/dx at offset -2..2
  const std::size_t n = values.size();
  // Horizontal pass: smoothed and differentiated along columns.
  std::vector<float> hs(n), hd(n);
  const float* v = values.data();
  for (int r = 0; r < rows; ++r) {
    const float* row = v + static_cast<std::size_t>(r) * cols;
    for (int c = 0; c < cols; ++c) {
      float s = 0.f, d = 0.f;
      for (int k = -2; k <= 2; ++k) {
        const float x = row[std::clamp(c + k, 0, cols - 1)];
        s += kSmooth[k + 2] * x;
        d += kDeriv[k + 2] * x;
      }
      hs[static_cast<std::size_t>(r) * cols + c] = s;
      hd[static_cast<std::size_t>(r) * cols + c] = d;
    }
  }
  // Vertical pass: d/d_row = deriv_rows(smooth_cols), d/d_col = smooth_rows(deriv_cols).
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      float gr = 0.f, gc = 0.f;
      for (int k = -2; k <= 2; ++k) {
        const std::size_t idx = static_cast<std::size_t>(std::clamp(r + k, 0, rows - 1)) * cols + c;
        gr += kDeriv[k + 2] * hs[idx];
        gc += kSmooth[k + 2] * hd[idx];
      }
      out.data()[static_cast<std::size_t>(r) * cols + c] = {gr, gc};
    }
  }
  return out;
}

}  // namespace orfield::observe
