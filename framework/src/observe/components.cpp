#include "orfield/observe/components.hpp"

namespace orfield::observe {

namespace {

constexpr int kSteps[8][2] = {{-1, 0}, {0, 1}, {1, 0}, {0, -1}, {-1, 1}, {1, 1}, {1, -1}, {-1, -1}};

// Flood fill of the cells equal to values[seed]; calls visit(k) once per cell.
template <class T, class Visit>
void flood(const core::Grid<T>& values, std::size_t seed, bool eight,
           std::vector<std::int32_t>* stack, std::vector<std::uint8_t>* seen, Visit visit) {
  const int rows = values.rows(), cols = values.cols();
  const T v = values.data()[seed];
  stack->clear();
  stack->push_back(static_cast<std::int32_t>(seed));
  (*seen)[seed] = 1;
  while (!stack->empty()) {
    const std::int32_t k = stack->back();
    stack->pop_back();
    visit(k);
    const int r = k / cols, c = k % cols;
    for (int n = 0; n < (eight ? 8 : 4); ++n) {
      const int nr = r + kSteps[n][0], nc = c + kSteps[n][1];
      if (nr < 0 || nr >= rows || nc < 0 || nc >= cols) continue;
      const std::int32_t nk = nr * cols + nc;
      if ((*seen)[nk] || values.data()[nk] != v) continue;
      (*seen)[nk] = 1;
      stack->push_back(nk);
    }
  }
}

template <class T>
core::Grid<std::uint8_t> regionOfImpl(const core::Grid<T>& values, core::CellIndex seed,
                                      bool eight) {
  core::Grid<std::uint8_t> out(values.geometry(), 0);
  if (!values.contains(seed)) return out;
  std::vector<std::int32_t> stack;
  std::vector<std::uint8_t> seen(values.size(), 0);
  flood(values, values.geometry().linearIndex(seed), eight, &stack, &seen,
        [&](std::int32_t k) { out.data()[k] = 1; });
  return out;
}

}  // namespace

core::Grid<std::int32_t> labelComponents(const core::Grid<std::uint8_t>& mask, bool eight,
                                         std::vector<int>* sizes) {
  core::Grid<std::int32_t> ids(mask.geometry(), 0);
  std::vector<int> count{0};
  std::vector<std::int32_t> stack;
  std::vector<std::uint8_t> seen(mask.size(), 0);
  for (std::size_t k = 0; k < mask.size(); ++k) {
    if (!mask.data()[k] || seen[k]) continue;
    const std::int32_t id = static_cast<std::int32_t>(count.size());
    int n = 0;
    flood(mask, k, eight, &stack, &seen, [&](std::int32_t q) {
      ids.data()[q] = id;
      ++n;
    });
    count.push_back(n);
  }
  if (sizes) *sizes = std::move(count);
  return ids;
}

core::Grid<std::uint8_t> regionOfMask(const core::Grid<std::uint8_t>& mask, core::CellIndex seed,
                                      bool eight) {
  return regionOfImpl(mask, seed, eight);
}

core::Grid<std::uint8_t> regionOfLabel(const core::Grid<std::uint16_t>& labels,
                                       core::CellIndex seed, bool eight) {
  return regionOfImpl(labels, seed, eight);
}

void removeSmallLabelRegions(core::Grid<std::uint16_t>* labels, int min_cells) {
  std::vector<std::int32_t> stack, cells;
  std::vector<std::uint8_t> seen(labels->size(), 0);
  for (std::size_t k = 0; k < labels->size(); ++k) {
    if (seen[k] || labels->data()[k] == 0) continue;
    cells.clear();
    flood(*labels, k, false, &stack, &seen, [&](std::int32_t q) { cells.push_back(q); });
    if (static_cast<int>(cells.size()) < min_cells) {
      for (std::int32_t q : cells) labels->data()[q] = 0;
    }
  }
}

}  // namespace orfield::observe
