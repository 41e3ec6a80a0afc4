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

// Per-thread work buffers of the transforms below, kept between calls: a 400 x 400 grid needs a
// few MB of them, and fresh pages of that size cost more than the transforms themselves.
struct Scratch {
  Envelope env;
  std::vector<float> f, d2;
  std::vector<int> frow, arg, last;
};

Scratch& scratch() {
  thread_local Scratch s;
  return s;
}

}  // namespace

// nearestSeedTransform() is defined in initial_field.cpp, next to the streaming nearest-seed rows
// that the initial field and the nearest-segment field use directly.

core::Grid<float> maskDistance(const core::Grid<std::uint8_t>& mask,
                               core::Grid<std::int32_t>* nearest) {
  const core::GridGeometry& g = mask.geometry();
  const int rows = g.rows, cols = g.cols;
  const std::size_t n = static_cast<std::size_t>(rows) * cols;
  core::Grid<float> dist(g, kInf);
  if (nearest) {  // reuses its storage when it already has this size
    if (nearest->geometry() == g && nearest->size() == g.cellCount()) {
      nearest->fill(-1);
    } else {
      *nearest = core::Grid<std::int32_t>(g, -1);
    }
  }
  // Pass 1 per column: the row of the nearest zero cell above or below (two sweeps, row-major
  // order; on equal distance the one above wins).
  Scratch& sc = scratch();
  auto& f = sc.f;
  auto& frow = sc.frow;
  auto& last = sc.last;
  f.resize(n);
  frow.resize(n);
  const std::uint8_t* m = mask.data();
  last.assign(cols, -1);
  for (int r = 0; r < rows; ++r) {
    const std::size_t base = static_cast<std::size_t>(r) * cols;
    for (int c = 0; c < cols; ++c) {
      if (m[base + c] == 0) last[c] = r;
      frow[base + c] = last[c];
    }
  }
  last.assign(cols, -1);
  for (int r = rows - 1; r >= 0; --r) {
    const std::size_t base = static_cast<std::size_t>(r) * cols;
    for (int c = 0; c < cols; ++c) {
      const std::size_t k = base + c;
      if (m[k] == 0) last[c] = r;
      if (last[c] >= 0 && (frow[k] < 0 || last[c] - r < r - frow[k])) frow[k] = last[c];
      if (frow[k] >= 0) {
        const float d = static_cast<float>(frow[k] - r);
        f[k] = d * d;
      } else {
        f[k] = kInf;
      }
    }
  }
  sc.d2.resize(cols);
  sc.arg.resize(cols);
  for (int r = 0; r < rows; ++r) {
    const std::size_t base = static_cast<std::size_t>(r) * cols;
    sc.env.run(f.data() + base, cols, 0, cols, sc.d2.data(), sc.arg.data());
    for (int c = 0; c < cols; ++c) {
      const int a = sc.arg[c];
      if (a < 0) continue;
      dist.data()[base + c] = std::sqrt(sc.d2[c]);
      if (nearest) nearest->data()[base + c] = frow[base + a] * cols + a;
    }
  }
  return dist;
}

// sobel5() is defined in field_builders.cpp, next to the gradient field that runs its two passes
// on its own buffers.

}  // namespace orfield::observe
