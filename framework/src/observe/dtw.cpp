#include "orfield/observe/dtw.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>

#include "orfield/observe/route_window.hpp"

namespace orfield::observe {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The step taken into a cell, two bits a cell: 0 diagonal, 1 from above (i-1), 2 from left (j-1).
class StepBits {
 public:
  StepBits(std::size_t rows, std::size_t width) : width_(width), bits_((rows * width + 3) / 4, 0) {}
  void set(std::size_t row, std::size_t j, std::uint8_t s) {
    const std::size_t k = row * width_ + j;
    bits_[k / 4] = static_cast<std::uint8_t>(bits_[k / 4] | (s << (2 * (k % 4))));
  }
  std::uint8_t at(std::size_t row, std::size_t j) const {
    const std::size_t k = row * width_ + j;
    return (bits_[k / 4] >> (2 * (k % 4))) & 3u;
  }

 private:
  std::size_t width_;
  std::vector<std::uint8_t> bits_;
};

// One alignment. Rows are trajectory indices, columns route indices; every cost row is computed
// over the columns 0..w-1 only, which is exact since a cell depends on columns <= its own.
class DtwAligner {
 public:
  DtwAligner(const core::Path& trajectory, const core::Path& route, std::size_t budget_bytes)
      : t_(trajectory.points),
        r_(route.points),
        budget_cells_(std::max<std::size_t>(budget_bytes, 1) * 4),
        out_(t_.size(), 0),
        closest_(t_.size(), kInf) {}

  std::vector<std::size_t> run() {
    solve(0, t_.size(), nullptr, r_.size() - 1);
    return std::move(out_);
  }

 private:
  double cost(std::size_t i, std::size_t j) const { return (t_[i] - r_[j]).norm(); }

  // Row i of the cumulative cost (columns 0..w-1) from row i-1 (`prev`, unused for row 0); the
  // steps go to `steps` row `step_row` when given. Tie order: diagonal, above, left.
  void relaxRow(std::size_t i, const double* prev, double* cur, std::size_t w, StepBits* steps,
                std::size_t step_row) const {
    for (std::size_t j = 0; j < w; ++j) {
      const double c = cost(i, j);
      if (i == 0 && j == 0) {
        cur[j] = c;
        continue;
      }
      const double diag = (i > 0 && j > 0) ? prev[j - 1] : kInf;
      const double up = i > 0 ? prev[j] : kInf;
      const double left = j > 0 ? cur[j - 1] : kInf;
      std::uint8_t s = 0;
      double b = diag;
      if (up < b) b = up, s = 1;
      if (left < b) b = left, s = 2;
      cur[j] = c + b;
      if (steps) steps->set(step_row, j, s);
    }
  }

  // Rows a..b-1 from the cost row before them (`before`, null for a == 0); the result is row
  // b-1, and the steps of every row when `steps` is given.
  std::vector<double> forward(std::size_t a, std::size_t b, const std::vector<double>* before,
                              std::size_t w, StepBits* steps) const {
    std::vector<double> prev = before ? std::vector<double>(before->begin(), before->begin() + w)
                                      : std::vector<double>(w, kInf);
    std::vector<double> cur(w);
    for (std::size_t i = a; i < b; ++i) {
      relaxRow(i, prev.data(), cur.data(), w, steps, i - a);
      std::swap(prev, cur);
    }
    return prev;
  }

  // Records cell (i, j) of the path: the closest route index of row i (the first visited wins a
  // tie, as the back-trace visits a row from its right end).
  void visit(std::size_t i, std::size_t j) {
    const double d = cost(i, j);
    if (d < closest_[i]) closest_[i] = d, out_[i] = j;
  }

  // Back-trace through rows a..b-1 from (b-1, j_end); returns the column at which the path
  // enters row a-1 (0 when it ends at (0, 0)).
  std::size_t trace(std::size_t a, std::size_t b, std::size_t j_end, const StepBits& steps) {
    std::size_t i = b - 1, j = j_end;
    for (;;) {
      visit(i, j);
      if (i == 0 && j == 0) return 0;
      const std::uint8_t s = (i == 0) ? 2 : (j == 0) ? 1 : steps.at(i - a, j);
      if (s != 2 && i == a) return s == 0 ? j - 1 : j;
      if (s != 2) --i;
      if (s != 1) --j;
    }
  }

  // The path through rows a..b-1, which leaves row b-1 at column j_end; returns the column at
  // which it enters row a-1.
  std::size_t solve(std::size_t a, std::size_t b, const std::vector<double>* before,
                    std::size_t j_end) {
    const std::size_t w = j_end + 1;
    if (b - a == 1 || (b - a) * w <= budget_cells_) {
      StepBits steps(b - a, w);
      forward(a, b, before, w, &steps);
      return trace(a, b, j_end, steps);
    }
    const std::size_t mid = a + (b - a) / 2;
    std::size_t entry = 0;
    {
      const std::vector<double> row = forward(a, mid, before, w, nullptr);
      entry = solve(mid, b, &row, j_end);
    }
    return solve(a, mid, before, entry);
  }

  const std::vector<Eigen::Vector2d>& t_;
  const std::vector<Eigen::Vector2d>& r_;
  std::size_t budget_cells_;
  std::vector<std::size_t> out_;
  std::vector<double> closest_;
};

}  // namespace

std::vector<std::size_t> dtwAlignWithin(const core::Path& trajectory, const core::Path& route,
                                        std::size_t step_budget_bytes) {
  if (trajectory.points.empty() || route.points.empty()) return {};
  return DtwAligner(trajectory, route, step_budget_bytes).run();
}

std::vector<std::size_t> dtwAlign(const core::Path& trajectory, const core::Path& route) {
  return dtwAlignWithin(trajectory, route, kDtwStepBudgetBytes);
}

}  // namespace orfield::observe
