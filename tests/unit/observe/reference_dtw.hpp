// quadraticDtw: the straightforward DTW (full cost matrix, one back-pointer per cell), as
// observe::dtwAlign was before its memory was bounded. The reference the DTW tests compare with.
#pragma once

#include <limits>
#include <vector>

#include "orfield/core/path.hpp"

namespace orfield::test {

inline std::vector<std::size_t> quadraticDtw(const core::Path& a, const core::Path& b) {
  const std::size_t n = a.size(), m = b.size();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::vector<double>> cost(n, std::vector<double>(m, inf));
  std::vector<std::vector<int>> step(n, std::vector<int>(m, 0));
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < m; ++j) {
      const double c = (a.points[i] - b.points[j]).norm();
      if (i == 0 && j == 0) {
        cost[i][j] = c;
        continue;
      }
      const double diag = i > 0 && j > 0 ? cost[i - 1][j - 1] : inf;
      const double up = i > 0 ? cost[i - 1][j] : inf;
      const double left = j > 0 ? cost[i][j - 1] : inf;
      int s = 0;
      double best = diag;
      if (up < best) best = up, s = 1;
      if (left < best) best = left, s = 2;
      cost[i][j] = c + best;
      step[i][j] = s;
    }
  }
  std::vector<std::size_t> out(n, 0);
  std::vector<double> closest(n, inf);
  std::size_t i = n - 1, j = m - 1;
  while (true) {
    const double d = (a.points[i] - b.points[j]).norm();
    if (d < closest[i]) closest[i] = d, out[i] = j;
    if (i == 0 && j == 0) break;
    const int s = i == 0 ? 2 : j == 0 ? 1 : step[i][j];
    if (s == 0)
      --i, --j;
    else if (s == 1)
      --i;
    else
      --j;
  }
  return out;
}

}  // namespace orfield::test
