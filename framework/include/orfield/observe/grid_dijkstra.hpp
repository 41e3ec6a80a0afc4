// 8-connected grid Dijkstra (step costs 1 and sqrt 2, in cells) from a set of source cells over
// the cells of a mask. Every reached cell keeps its cost and the step that reached it, which
// gives the direction towards the sources (the paper's Di. field and the label sign).
#pragma once

#include <cstdint>
#include <vector>

#include "orfield/core/typed_grid.hpp"
#include "orfield/export.hpp"

namespace orfield::observe {

struct DijkstraResult {
  core::Grid<float> cost;          // path cost to the nearest source [cells]; +inf if unreached
  core::Grid<std::int8_t> parent;  // 0..7: neighbour one step closer to the sources; -1: source
                                   // or unreached (see kNeighbours)
  // (d_row, d_col) offsets of the 8 neighbours, indexed by parent codes.
  static constexpr int kNeighbours[8][2] = {{-1, 0}, {-1, 1}, {0, 1},  {1, 1},
                                            {1, 0},  {1, -1}, {0, -1}, {-1, -1}};
  bool reached(core::CellIndex c) const { return cost.at(c) < 1e30f; }
};

// Runs from `sources` (cells outside the grid or the mask are ignored) over cells with
// mask != 0. `step_cost` (optional, >= 1 per cell, on the mask's grid): every step into a cell is
// multiplied by that cell's value, e.g. to keep paths away from the free-space edges.
ORFIELD_API DijkstraResult gridDijkstra(const core::Grid<std::uint8_t>& mask,
                                        const std::vector<core::CellIndex>& sources,
                                        const core::Grid<float>* step_cost = nullptr);

// The back-traced cell path from `from` to the nearest source (empty when unreached).
ORFIELD_API std::vector<core::CellIndex> traceToSource(const DijkstraResult& result,
                                                       core::CellIndex from);

}  // namespace orfield::observe
