#include "orfield/observe/field_builders.hpp"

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

core::Grid<std::uint8_t> inverted(const core::Grid<std::uint8_t>& m) {
  core::Grid<std::uint8_t> out(m.geometry(), 0);
  for (std::size_t k = 0; k < m.size(); ++k) out.data()[k] = m.data()[k] ? 0 : 1;
  return out;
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
  core::Grid<std::int32_t> nearest;
  const core::Grid<std::uint8_t> outside = inverted(free);
  (void)maskDistance(outside, &nearest);  // nearest free cell for every non-free cell
  const int cols = free.cols();
  for (std::size_t k = 0; k < free.size(); ++k) {
    if (free.data()[k]) continue;
    const std::int32_t n = nearest.data()[k];
    if (n < 0) continue;
    const int r = static_cast<int>(k) / cols, c = static_cast<int>(k) % cols;
    field->vectors().data()[k] =
        cellToBody(static_cast<float>(n / cols - r), static_cast<float>(n % cols - c));
  }
}

core::OrField dijkstraField(const core::Grid<std::uint8_t>& free,
                            const std::vector<core::CellIndex>& targets, bool outside_back_in,
                            DijkstraResult* dijkstra) {
  core::OrField field(free.geometry());
  DijkstraResult d = gridDijkstra(free, targets);
  const int rows = free.rows(), cols = free.cols();
  auto* v = field.vectors().data();
  for (std::size_t k = 0; k < free.size(); ++k) {
    const int p = d.parent.data()[k];
    if (p >= 0) {
      v[k] = cellToBody(static_cast<float>(DijkstraResult::kNeighbours[p][0]),
                        static_cast<float>(DijkstraResult::kNeighbours[p][1]));
    }
  }
  for (const core::CellIndex& t : targets) {  // sources have no parent: take the neighbours'
    if (!free.contains(t) || !free.at(t)) continue;
    Eigen::Vector2f sum = Eigen::Vector2f::Zero();
    for (const auto& n : DijkstraResult::kNeighbours) {
      const core::CellIndex q{t.row + n[0], t.col + n[1]};
      if (q.row >= 0 && q.row < rows && q.col >= 0 && q.col < cols) sum -= field.at(q);
    }
    field.at(t) = sum.norm() > 1e-6f ? Eigen::Vector2f(sum.normalized()) : Eigen::Vector2f::Zero();
  }
  if (outside_back_in) fillBackInside(free, &field);
  if (dijkstra) *dijkstra = std::move(d);
  return field;
}

GradientField gradientField(const core::Grid<std::uint8_t>& free,
                            const std::vector<core::CellIndex>& targets,
                            const GradientFieldOptions& options) {
  const core::GridGeometry& g = free.geometry();
  GradientField out{core::OrField(g), core::Grid<std::uint8_t>(g, 0), {}};
  core::OrField toward = dijkstraField(free, targets, false, &out.dijkstra);

  // S_in: EDT of free space (0 outside); S_out: EDT of the complement (0 inside).
  core::Grid<float> s_in = maskDistance(free);
  const core::Grid<std::uint8_t> outside = inverted(free);
  core::Grid<std::int32_t> nearest_free;
  core::Grid<float> s_out = maskDistance(outside, &nearest_free);
  for (std::size_t k = 0; k < free.size(); ++k) {
    if (!free.data()[k] || !std::isfinite(s_in.data()[k]))
      s_in.data()[k] = free.data()[k] ? 1e4f : 0.f;
    if (free.data()[k] || !std::isfinite(s_out.data()[k])) s_out.data()[k] = 0.f;
  }
  const core::Grid<Eigen::Vector2f> g_in = sobel5(s_in);
  const core::Grid<Eigen::Vector2f> g_out = sobel5(s_out);
  // The 5 x 5 Sobel of a unit-slope ramp is 128 (derivative gain 8 times smoothing gain 16).
  constexpr float kSobelGain = 128.f;
  const float eps = options.ridge_epsilon * kSobelGain;
  const int cols = g.cols;
  auto* f = out.field.vectors().data();
  auto* sup = out.supervised.data();
  for (std::size_t k = 0; k < free.size(); ++k) {
    if (free.data()[k]) {
      const Eigen::Vector2f gr = g_in.data()[k];
      const bool reached = out.dijkstra.cost.data()[k] < 1e30f;
      const bool source = reached && out.dijkstra.parent.data()[k] < 0;
      const Eigen::Vector2f dij = toward.vectors().data()[k];  // body frame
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
      const Eigen::Vector2f go = g_out.data()[k];
      if (go.norm() > eps) {
        f[k] = cellToBody(-go.x(), -go.y());  // against the growth of S_out: back in
        sup[k] = 1;
      } else if (nearest_free.data()[k] >= 0) {
        const std::int32_t n = nearest_free.data()[k];
        const int r = static_cast<int>(k) / cols, c = static_cast<int>(k) % cols;
        f[k] = cellToBody(static_cast<float>(n / cols - r), static_cast<float>(n % cols - c));
      }
    }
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
