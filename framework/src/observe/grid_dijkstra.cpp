#include "orfield/observe/grid_dijkstra.hpp"

#include <cmath>
#include <limits>
#include <queue>

namespace orfield::observe {

DijkstraResult gridDijkstra(const core::Grid<std::uint8_t>& mask,
                            const std::vector<core::CellIndex>& sources) {
  const core::GridGeometry& g = mask.geometry();
  const float inf = std::numeric_limits<float>::infinity();
  DijkstraResult out{core::Grid<float>(g, inf), core::Grid<std::int8_t>(g, -1)};
  const int rows = g.rows, cols = g.cols;
  using Item = std::pair<float, std::int32_t>;
  std::vector<Item> storage;
  storage.reserve(g.cellCount() / 4);
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open(std::greater<>{},
                                                                    std::move(storage));
  float* cost = out.cost.data();
  std::int8_t* parent = out.parent.data();
  const std::uint8_t* m = mask.data();
  for (const core::CellIndex& s : sources) {
    if (!g.contains(s)) continue;
    const std::int32_t k = static_cast<std::int32_t>(g.linearIndex(s));
    if (m[k] == 0 || cost[k] == 0.f) continue;
    cost[k] = 0.f;
    open.push({0.f, k});
  }
  constexpr float kDiag = 1.41421356f;
  while (!open.empty()) {
    const auto [d, k] = open.top();
    open.pop();
    if (d > cost[k]) continue;
    const int r = k / cols, c = k % cols;
    for (int n = 0; n < 8; ++n) {
      const int nr = r + DijkstraResult::kNeighbours[n][0];
      const int nc = c + DijkstraResult::kNeighbours[n][1];
      if (nr < 0 || nr >= rows || nc < 0 || nc >= cols) continue;
      const std::int32_t nk = nr * cols + nc;
      if (m[nk] == 0) continue;
      const float nd = d + ((n & 1) ? kDiag : 1.f);
      if (nd < cost[nk]) {
        cost[nk] = nd;
        parent[nk] = static_cast<std::int8_t>((n + 4) & 7);  // the step back towards k
        open.push({nd, nk});
      }
    }
  }
  return out;
}

std::vector<core::CellIndex> traceToSource(const DijkstraResult& result, core::CellIndex from) {
  std::vector<core::CellIndex> path;
  if (!result.cost.contains(from) || !result.reached(from)) return path;
  core::CellIndex c = from;
  path.push_back(c);
  for (std::size_t guard = 0; guard < result.cost.size(); ++guard) {
    const int p = result.parent.at(c);
    if (p < 0) break;
    c = {c.row + DijkstraResult::kNeighbours[p][0], c.col + DijkstraResult::kNeighbours[p][1]};
    path.push_back(c);
  }
  return path;
}

}  // namespace orfield::observe
