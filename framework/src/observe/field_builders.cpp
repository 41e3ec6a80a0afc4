#include "orfield/observe/field_builders.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "orfield/observe/distance_transform.hpp"

namespace orfield::observe {

namespace {

// A (d_row, d_col) direction as a unit body-frame vector; zero stays zero.
Eigen::Vector2f cellToBody(float d_row, float d_col) {
  const float n = std::hypot(d_row, d_col);
  if (!(n > 0.f)) return Eigen::Vector2f::Zero();
  return {-d_row / n, -d_col / n};
}

// Per-thread work grids kept between calls (fresh pages of 400 x 400 grids cost more than the
// work done on them).
struct Scratch {
  core::Grid<std::uint8_t> outside;
  core::Grid<std::int32_t> nearest;
  core::OrField toward;
  core::Grid<float> s_in;  // a caller's free-space EDT, copied (storage reused)
  std::vector<float> hs_in, hd_in, hs_out, hd_out, row;  // Sobel passes
};

Scratch& scratch() {
  thread_local Scratch s;
  return s;
}

// *out = 1 where m == 0, else 0 (its storage reused when the size matches).
void invertInto(const core::Grid<std::uint8_t>& m, core::Grid<std::uint8_t>* out) {
  if (!(out->geometry() == m.geometry()) || out->size() != m.size()) {
    *out = core::Grid<std::uint8_t>(m.geometry(), 0);
  }
  for (std::size_t k = 0; k < m.size(); ++k) out->data()[k] = m.data()[k] ? 0 : 1;
}

// The Di. directions of a Dijkstra run into *field (storage reused when the size matches): on
// reached cells the unit step towards the targets, on target cells their neighbours' mean (in
// target order), 0 elsewhere.
void dijkstraDirections(const core::Grid<std::uint8_t>& free,
                        const std::vector<core::CellIndex>& targets, const DijkstraResult& d,
                        core::OrField* field) {
  if (!(field->geometry() == free.geometry()) || field->vectors().size() != free.size()) {
    *field = core::OrField(free.geometry());
  } else {
    field->vectors().fill(Eigen::Vector2f::Zero());
  }
  const int rows = free.rows(), cols = free.cols();
  Eigen::Vector2f step[8];
  for (int n = 0; n < 8; ++n) {
    step[n] = cellToBody(static_cast<float>(DijkstraResult::kNeighbours[n][0]),
                         static_cast<float>(DijkstraResult::kNeighbours[n][1]));
  }
  auto* v = field->vectors().data();
  const std::int8_t* parent = d.parent.data();
  for (std::size_t k = 0; k < free.size(); ++k) {
    if (parent[k] >= 0) v[k] = step[parent[k]];
  }
  for (const core::CellIndex& t : targets) {  // sources have no parent: take the neighbours'
    if (!free.contains(t) || !free.at(t)) continue;
    Eigen::Vector2f sum = Eigen::Vector2f::Zero();
    for (const auto& n : DijkstraResult::kNeighbours) {
      const core::CellIndex q{t.row + n[0], t.col + n[1]};
      if (q.row >= 0 && q.row < rows && q.col >= 0 && q.col < cols) sum -= field->at(q);
    }
    field->at(t) = sum.norm() > 1e-6f ? Eigen::Vector2f(sum.normalized()) : Eigen::Vector2f::Zero();
  }
}

// Unit vectors back towards free space on the non-free cells of *field.
void fillBackInsideImpl(const core::Grid<std::uint8_t>& free, core::OrField* field) {
  Scratch& sc = scratch();
  invertInto(free, &sc.outside);
  (void)maskDistance(sc.outside, &sc.nearest);  // nearest free cell for every non-free cell
  const int cols = free.cols();
  for (std::size_t k = 0; k < free.size(); ++k) {
    if (free.data()[k]) continue;
    const std::int32_t n = sc.nearest.data()[k];
    if (n < 0) continue;
    const int r = static_cast<int>(k) / cols, c = static_cast<int>(k) % cols;
    field->vectors().data()[k] =
        cellToBody(static_cast<float>(n / cols - r), static_cast<float>(n % cols - c));
  }
}

// sobel5() in two steps. Rows: the 5-tap smoothing (1 4 6 4 1) and derivative (-1 -2 0 2 1) along
// each row of `v`, replicate border, into hs and hd. Columns: the other tap along the column,
// d/d_row = deriv(hs), d/d_col = smooth(hd), for one output row. Every sum starts at 0 and adds
// the taps in the order -2 .. 2, so the interior loops (no clamping, vectorisable) and the
// border loops give the same floats.
constexpr float kSmooth[5] = {1.f, 4.f, 6.f, 4.f, 1.f};
constexpr float kDeriv[5] = {-1.f, -2.f, 0.f, 2.f, 1.f};  // d/dx at offset -2..2

void sobelRows(const float* v, int rows, int cols, float* hs, float* hd) {
  for (int r = 0; r < rows; ++r) {
    const float* row = v + static_cast<std::size_t>(r) * cols;
    float* s_out = hs + static_cast<std::size_t>(r) * cols;
    float* d_out = hd + static_cast<std::size_t>(r) * cols;
    auto border = [&](int c) {
      float s = 0.f, d = 0.f;
      for (int k = -2; k <= 2; ++k) {
        const float x = row[std::clamp(c + k, 0, cols - 1)];
        s += kSmooth[k + 2] * x;
        d += kDeriv[k + 2] * x;
      }
      s_out[c] = s;
      d_out[c] = d;
    };
    const int lo = std::min(2, cols), hi = std::max(lo, cols - 2);
    for (int c = 0; c < lo; ++c) border(c);
    for (int c = lo; c < hi; ++c) {
      float s = 0.f, d = 0.f;
      s += kSmooth[0] * row[c - 2];
      s += kSmooth[1] * row[c - 1];
      s += kSmooth[2] * row[c];
      s += kSmooth[3] * row[c + 1];
      s += kSmooth[4] * row[c + 2];
      d += kDeriv[0] * row[c - 2];
      d += kDeriv[1] * row[c - 1];
      d += kDeriv[2] * row[c];
      d += kDeriv[3] * row[c + 1];
      d += kDeriv[4] * row[c + 2];
      s_out[c] = s;
      d_out[c] = d;
    }
    for (int c = hi; c < cols; ++c) border(c);
  }
}

void sobelColumns(const float* hs, const float* hd, int rows, int cols, int r, float* gr,
                  float* gc) {
  const float* s[5];
  const float* d[5];
  for (int k = 0; k < 5; ++k) {
    const std::size_t base = static_cast<std::size_t>(std::clamp(r + k - 2, 0, rows - 1)) * cols;
    s[k] = hs + base;
    d[k] = hd + base;
  }
  for (int c = 0; c < cols; ++c) {
    float a = 0.f, b = 0.f;
    a += kDeriv[0] * s[0][c];
    a += kDeriv[1] * s[1][c];
    a += kDeriv[2] * s[2][c];
    a += kDeriv[3] * s[3][c];
    a += kDeriv[4] * s[4][c];
    b += kSmooth[0] * d[0][c];
    b += kSmooth[1] * d[1][c];
    b += kSmooth[2] * d[2][c];
    b += kSmooth[3] * d[3][c];
    b += kSmooth[4] * d[4][c];
    gr[c] = a;
    gc[c] = b;
  }
}

// The 5 x 5 Sobel of a unit-slope ramp is 128 (derivative gain 8 times smoothing gain 16).
constexpr float kSobelGain = 128.f;

// Gr. on one non-free cell (r, c): against the growth of S_out (gradient `go`), i.e. back in,
// supervised; where that gradient vanishes, unsupervised towards the nearest free cell.
void outsideCell(const Eigen::Vector2f& go, std::int32_t nearest_free, int r, int c, int cols,
                 float eps, Eigen::Vector2f* f, std::uint8_t* sup) {
  if (go.norm() > eps) {
    *f = cellToBody(-go.x(), -go.y());
    *sup = 1;
  } else if (nearest_free >= 0) {
    *f = cellToBody(static_cast<float>(nearest_free / cols - r),
                    static_cast<float>(nearest_free % cols - c));
  }
}

// S_out of Gr.: the EDT of the complement of free space, 0 inside free space and where no free
// cell exists; sc->nearest receives every non-free cell's nearest free cell.
core::Grid<float> outsideDistance(const core::Grid<std::uint8_t>& free, Scratch* sc) {
  invertInto(free, &sc->outside);
  core::Grid<float> s_out = maskDistance(sc->outside, &sc->nearest);
  for (std::size_t k = 0; k < free.size(); ++k) {
    if (free.data()[k] || !std::isfinite(s_out.data()[k])) s_out.data()[k] = 0.f;
  }
  return s_out;
}

}  // namespace

std::optional<core::CellIndex> nearestFreeCell(const core::Grid<std::uint8_t>& free,
                                               core::CellIndex cell) {
  std::optional<core::CellIndex> best;
  long best_d = std::numeric_limits<long>::max();
  for (int r = 0; r < free.rows(); ++r) {
    const long dr = r - cell.row;
    if (dr * dr >= best_d) continue;
    const std::uint8_t* row = free.data() + static_cast<std::size_t>(r) * free.cols();
    for (int c = 0; c < free.cols(); ++c) {
      if (!row[c]) continue;
      const long dc = c - cell.col, d = dr * dr + dc * dc;
      if (d < best_d) best_d = d, best = core::CellIndex{r, c};
    }
  }
  return best;
}

void fillBackInside(const core::Grid<std::uint8_t>& free, core::OrField* field) {
  fillBackInsideImpl(free, field);
}

core::OrField dijkstraField(const core::Grid<std::uint8_t>& free,
                            const std::vector<core::CellIndex>& targets, bool outside_back_in,
                            DijkstraResult* dijkstra) {
  core::OrField field;
  DijkstraResult d = gridDijkstra(free, targets);
  dijkstraDirections(free, targets, d, &field);
  if (outside_back_in) fillBackInsideImpl(free, &field);
  if (dijkstra) *dijkstra = std::move(d);
  return field;
}

GradientField gradientField(const core::Grid<std::uint8_t>& free,
                            const std::vector<core::CellIndex>& targets,
                            const GradientFieldOptions& options) {
  const core::GridGeometry& g = free.geometry();
  GradientField out{core::OrField(g), core::Grid<std::uint8_t>(g, 0), gridDijkstra(free, targets)};
  Scratch& sc = scratch();
  dijkstraDirections(free, targets, out.dijkstra, &sc.toward);

  // S_in: EDT of free space (0 outside); S_out: EDT of the complement (0 inside).
  if (options.free_distance != nullptr && options.free_distance->geometry() == g) {
    sc.s_in = *options.free_distance;
  } else {
    sc.s_in = maskDistance(free);
  }
  core::Grid<float>& s_in = sc.s_in;
  core::Grid<float> s_out = outsideDistance(free, &sc);
  for (std::size_t k = 0; k < free.size(); ++k) {
    if (!free.data()[k] || !std::isfinite(s_in.data()[k]))
      s_in.data()[k] = free.data()[k] ? 1e4f : 0.f;
  }
  const float eps = options.ridge_epsilon * kSobelGain;
  const int rows = g.rows, cols = g.cols;
  auto* f = out.field.vectors().data();
  auto* sup = out.supervised.data();
  const auto* toward = sc.toward.vectors().data();
  const std::int32_t* nearest_free = sc.nearest.data();
  // The 5 x 5 Sobel gradients of S_in (used inside) and S_out (used outside), row by row.
  const std::size_t n = free.size();
  for (auto* buf : {&sc.hs_in, &sc.hd_in, &sc.hs_out, &sc.hd_out}) buf->resize(n);
  sc.row.resize(4 * static_cast<std::size_t>(cols));
  sobelRows(s_in.data(), rows, cols, sc.hs_in.data(), sc.hd_in.data());
  sobelRows(s_out.data(), rows, cols, sc.hs_out.data(), sc.hd_out.data());
  float* gr_in = sc.row.data();
  float* gc_in = gr_in + cols;
  float* gr_out = gc_in + cols;
  float* gc_out = gr_out + cols;
  for (int r = 0; r < rows; ++r) {
    sobelColumns(sc.hs_in.data(), sc.hd_in.data(), rows, cols, r, gr_in, gc_in);
    sobelColumns(sc.hs_out.data(), sc.hd_out.data(), rows, cols, r, gr_out, gc_out);
    for (int c = 0; c < cols; ++c) {
      const std::size_t k = static_cast<std::size_t>(r) * cols + c;
      if (free.data()[k]) {
        const Eigen::Vector2f gr(gr_in[c], gc_in[c]);
        const bool reached = out.dijkstra.cost.data()[k] < 1e30f;
        const bool source = reached && out.dijkstra.parent.data()[k] < 0;
        const Eigen::Vector2f dij = toward[k];  // body frame
        if (gr.norm() <= eps) {
          if (options.fill_ridges) f[k] = dij;
          continue;
        }
        // Perpendicular in cell coordinates, (-g_col, g_row), then to the body frame.
        Eigen::Vector2f t = cellToBody(-gr.y(), gr.x());
        if (reached && t.dot(dij) < 0.f) t = -t;
        f[k] = t;
        sup[k] = (reached && !source) ? 1 : 0;
      } else {
        outsideCell({gr_out[c], gc_out[c]}, nearest_free[k], r, c, cols, eps, &f[k], &sup[k]);
      }
    }
  }
  return out;
}

GradientField backInsideGradient(const core::Grid<std::uint8_t>& free, float ridge_epsilon) {
  const core::GridGeometry& g = free.geometry();
  GradientField out{core::OrField(g), core::Grid<std::uint8_t>(g, 0), {}};
  Scratch& sc = scratch();
  const core::Grid<float> s_out = outsideDistance(free, &sc);
  const int rows = g.rows, cols = g.cols;
  sc.hs_out.resize(free.size());
  sc.hd_out.resize(free.size());
  sc.row.resize(2 * static_cast<std::size_t>(cols));
  sobelRows(s_out.data(), rows, cols, sc.hs_out.data(), sc.hd_out.data());
  float* gr_out = sc.row.data();
  float* gc_out = gr_out + cols;
  const float eps = ridge_epsilon * kSobelGain;
  for (int r = 0; r < rows; ++r) {
    sobelColumns(sc.hs_out.data(), sc.hd_out.data(), rows, cols, r, gr_out, gc_out);
    for (int c = 0; c < cols; ++c) {
      const std::size_t k = static_cast<std::size_t>(r) * cols + c;
      if (free.data()[k]) continue;
      outsideCell({gr_out[c], gc_out[c]}, sc.nearest.data()[k], r, c, cols, eps,
                  &out.field.vectors().data()[k], &out.supervised.data()[k]);
    }
  }
  return out;
}

core::Grid<Eigen::Vector2f> sobel5(const core::Grid<float>& values) {
  const int rows = values.rows(), cols = values.cols();
  core::Grid<Eigen::Vector2f> out(values.geometry(), Eigen::Vector2f::Zero());
  if (rows == 0 || cols == 0) return out;
  Scratch& sc = scratch();
  sc.hs_in.resize(values.size());
  sc.hd_in.resize(values.size());
  sc.row.resize(2 * static_cast<std::size_t>(cols));
  sobelRows(values.data(), rows, cols, sc.hs_in.data(), sc.hd_in.data());
  float* gr = sc.row.data();
  float* gc = gr + cols;
  for (int r = 0; r < rows; ++r) {
    sobelColumns(sc.hs_in.data(), sc.hd_in.data(), rows, cols, r, gr, gc);
    Eigen::Vector2f* o = out.data() + static_cast<std::size_t>(r) * cols;
    for (int c = 0; c < cols; ++c) o[c] = {gr[c], gc[c]};
  }
  return out;
}

void uniformFilter(core::OrField* field, int size) {
  if (size <= 1 || field->empty()) return;
  const int rows = field->geometry().rows, cols = field->geometry().cols, h = size / 2;
  // Summed-area table of both components (double: 400 x 400 sums stay exact enough).
  std::vector<Eigen::Vector2d> sat(static_cast<std::size_t>(rows + 1) * (cols + 1),
                                   Eigen::Vector2d::Zero());
  auto at = [&](int r, int c) -> Eigen::Vector2d& {
    return sat[static_cast<std::size_t>(r) * (cols + 1) + c];
  };
  const auto* v = field->vectors().data();
  for (int r = 0; r < rows; ++r) {
    Eigen::Vector2d row_sum = Eigen::Vector2d::Zero();
    for (int c = 0; c < cols; ++c) {
      row_sum += v[static_cast<std::size_t>(r) * cols + c].cast<double>();
      at(r + 1, c + 1) = at(r, c + 1) + row_sum;
    }
  }
  auto* out = field->vectors().data();
  for (int r = 0; r < rows; ++r) {
    const int r0 = std::max(0, r - h), r1 = std::min(rows, r + h + 1);
    for (int c = 0; c < cols; ++c) {
      const int c0 = std::max(0, c - h), c1 = std::min(cols, c + h + 1);
      const Eigen::Vector2d s = at(r1, c1) - at(r0, c1) - at(r1, c0) + at(r0, c0);
      out[static_cast<std::size_t>(r) * cols + c] =
          (s / static_cast<double>((r1 - r0) * (c1 - c0))).cast<float>();
    }
  }
}

void maskField(core::OrField* field, const core::Grid<std::uint8_t>& mask) {
  auto* v = field->vectors().data();
  for (std::size_t k = 0; k < mask.size() && k < field->vectors().size(); ++k) {
    if (!mask.data()[k]) v[k] = Eigen::Vector2f::Zero();
  }
}

}  // namespace orfield::observe
