#include "orfield/observe/grid_dijkstra.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace orfield::observe {

DijkstraResult gridDijkstra(const core::Grid<std::uint8_t>& mask,
                            const std::vector<core::CellIndex>& sources,
                            const core::Grid<float>* step_cost) {
  const core::GridGeometry& g = mask.geometry();
  const float inf = std::numeric_limits<float>::infinity();
  DijkstraResult out{core::Grid<float>(g, inf), core::Grid<std::int8_t>(g, -1)};
  const int rows = g.rows, cols = g.cols;
  // Min-heap of (cost, cell) packed into one 64-bit key: costs are >= 0, so their float bits
  // order like the costs, and the key order is the (cost, cell) order. That is a total order, so
  // the pop order, and with it every parent, does not depend on the heap. The heap lives in a
  // per-thread buffer kept between calls.
  thread_local std::vector<std::uint64_t> tls_open;
  std::vector<std::uint64_t>& open = tls_open;  // one TLS look-up, not one per use
  open.clear();
  const auto later = std::greater<>{};
  auto push = [&](float d, std::int32_t k) {
    open.push_back((static_cast<std::uint64_t>(std::bit_cast<std::uint32_t>(d)) << 32) |
                   static_cast<std::uint32_t>(k));
    std::push_heap(open.begin(), open.end(), later);
  };
  float* cost = out.cost.data();
  std::int8_t* parent = out.parent.data();
  const std::uint8_t* m = mask.data();
  const float* w =
      (step_cost != nullptr && step_cost->geometry() == g) ? step_cost->data() : nullptr;
  for (const core::CellIndex& s : sources) {
    if (!g.contains(s)) continue;
    const std::int32_t k = static_cast<std::int32_t>(g.linearIndex(s));
    if (m[k] == 0 || cost[k] == 0.f) continue;
    cost[k] = 0.f;
    push(0.f, k);
  }
  constexpr float kDiag = 1.41421356f;
  while (!open.empty()) {
    std::pop_heap(open.begin(), open.end(), later);
    const std::uint64_t top = open.back();
    open.pop_back();
    const float d = std::bit_cast<float>(static_cast<std::uint32_t>(top >> 32));
    const std::int32_t k = static_cast<std::int32_t>(top & 0xffffffffu);
    if (d > cost[k]) continue;
    const int r = k / cols, c = k % cols;
    for (int n = 0; n < 8; ++n) {
      const int nr = r + DijkstraResult::kNeighbours[n][0];
      const int nc = c + DijkstraResult::kNeighbours[n][1];
      if (nr < 0 || nr >= rows || nc < 0 || nc >= cols) continue;
      const std::int32_t nk = nr * cols + nc;
      if (m[nk] == 0) continue;
      const float step = (n & 1) ? kDiag : 1.f;
      const float nd = d + (w != nullptr ? step * w[nk] : step);
      if (nd < cost[nk]) {
        cost[nk] = nd;
        parent[nk] = static_cast<std::int8_t>((n + 4) & 7);  // the step back towards k
        push(nd, nk);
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
