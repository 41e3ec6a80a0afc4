#include <algorithm>
#include <string>

#include "orfield/observe/components.hpp"
#include "orfield/observe/distance_transform.hpp"
#include "orfield/observe/field_builders.hpp"
#include "orfield/observe/free_space.hpp"

namespace orfield::observe {

core::Status LabelFreeSpaceParams::validate() const {
  if (drivable.empty()) return core::invalidArgument("free_space.drivable must list >= 1 class");
  auto range = [](const char* name, int v, int lo, int hi) {
    return (v < lo || v > hi)
               ? core::invalidArgument(std::string("free_space.") + name + " = " +
                                       std::to_string(v) + " must be within [" +
                                       std::to_string(lo) + ", " + std::to_string(hi) + "]")
               : core::Status::ok();
  };
  ORFIELD_RETURN_IF_ERROR(range("ego_pad_radius_cells", ego_pad_radius_cells, 0, 1000));
  ORFIELD_RETURN_IF_ERROR(range("fill_radius_cells", fill_radius_cells, 0, 1000));
  ORFIELD_RETURN_IF_ERROR(range("min_region_cells", min_region_cells, 0, 1000000));
  return core::Status::ok();
}

namespace {

void fillFromNearest(core::Grid<std::uint16_t>* labels, int radius) {
  if (radius <= 0) return;
  Mask unlabelled(labels->geometry(), 0);
  for (std::size_t k = 0; k < labels->size(); ++k) unlabelled.data()[k] = labels->data()[k] == 0;
  core::Grid<std::int32_t> nearest;
  const core::Grid<float> d = maskDistance(unlabelled, &nearest);
  std::vector<std::uint16_t> src(labels->values());
  for (std::size_t k = 0; k < labels->size(); ++k) {
    if (src[k] == 0 && nearest.data()[k] >= 0 && d.data()[k] <= static_cast<float>(radius)) {
      labels->data()[k] = src[nearest.data()[k]];
    }
  }
}

}  // namespace

Mask componentNear(const Mask& mask, core::CellIndex seed) {
  if (mask.contains(seed) && mask.at(seed)) return regionOfMask(mask, seed, false);
  const auto near = nearestFreeCell(mask, seed);
  if (!near) return Mask(mask.geometry(), 0);
  return regionOfMask(mask, *near, false);
}

core::Grid<std::uint16_t> padLabels(const core::Grid<std::uint16_t>& labels,
                                    const LabelFreeSpaceParams& p) {
  core::Grid<std::uint16_t> out = labels;
  const core::CellIndex ego = labels.geometry().egoCell();
  const int r2 = p.ego_pad_radius_cells * p.ego_pad_radius_cells;
  for (int r = ego.row - p.ego_pad_radius_cells; r <= ego.row + p.ego_pad_radius_cells; ++r) {
    for (int c = ego.col - p.ego_pad_radius_cells; c <= ego.col + p.ego_pad_radius_cells; ++c) {
      const int dr = r - ego.row, dc = c - ego.col;
      if (!out.contains({r, c}) || dr * dr + dc * dc > r2) continue;
      if (out.at(r, c) == 0) out.at(r, c) = p.pad_label;
    }
  }
  fillFromNearest(&out, p.fill_radius_cells);
  removeSmallLabelRegions(&out, p.min_region_cells);
  fillFromNearest(&out, p.fill_radius_cells);
  return out;
}

Mask freeSpaceFromLabels(const core::Grid<std::uint16_t>& labels, const LabelFreeSpaceParams& p) {
  const core::Grid<std::uint16_t> padded = padLabels(labels, p);
  Mask free(labels.geometry(), 0);
  for (std::size_t k = 0; k < padded.size(); ++k) {
    const std::uint16_t l = padded.data()[k];
    free.data()[k] = std::find(p.drivable.begin(), p.drivable.end(), l) != p.drivable.end();
  }
  if (!p.connected_to_ego) return free;
  return componentNear(free, labels.geometry().egoCell());
}

double maskIoU(const Mask& a, const Mask& b) {
  std::size_t inter = 0, uni = 0;
  for (std::size_t k = 0; k < a.size() && k < b.size(); ++k) {
    const bool x = a.data()[k] != 0, y = b.data()[k] != 0;
    inter += (x && y);
    uni += (x || y);
  }
  return uni == 0 ? 1.0 : static_cast<double>(inter) / static_cast<double>(uni);
}

}  // namespace orfield::observe
