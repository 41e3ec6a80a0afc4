#include "orfield/plan/planning_circle.hpp"

#include <cmath>
#include <cstdlib>

namespace orfield::plan {
namespace {

bool touches8(core::CellIndex a, core::CellIndex b) {
  return std::abs(a.row - b.row) <= 1 && std::abs(a.col - b.col) <= 1;
}

}  // namespace

std::vector<core::CellIndex> planningCircleCells(const core::GridGeometry& geometry,
                                                 const Eigen::Vector2d& centre_m, double radius_m) {
  std::vector<core::CellIndex> ring;
  if (!(radius_m > 0.0) || !(geometry.resolution_m > 0.0)) return ring;
  // Dense angular sampling (a quarter of a cell of arc) visits every cell the circle crosses.
  const int n = static_cast<int>(std::ceil(8.0 * M_PI * radius_m / geometry.resolution_m)) + 8;
  std::vector<core::CellIndex> crossed;
  crossed.reserve(n / 2);
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * M_PI * i / n;
    const core::CellIndex c =
        geometry.cellOf(centre_m + radius_m * Eigen::Vector2d(std::cos(a), std::sin(a)));
    if (crossed.empty() || !(crossed.back() == c)) crossed.push_back(c);
  }
  while (crossed.size() > 1 && crossed.back() == crossed.front()) crossed.pop_back();
  // Thin to 8-connected: drop a cell when its kept predecessor already touches its successor.
  const std::size_t m = crossed.size();
  std::vector<core::CellIndex> thin;
  thin.reserve(m);
  for (std::size_t i = 0; i < m; ++i) {
    const core::CellIndex next = crossed[(i + 1) % m];
    if (!thin.empty() && touches8(thin.back(), next) && i + 1 < m) continue;
    thin.push_back(crossed[i]);
  }
  for (const core::CellIndex& c : thin) {
    if (geometry.contains(c)) ring.push_back(c);
  }
  return ring;
}

}  // namespace orfield::plan
