// Grid<T>: a row-major array of T laid out by a GridGeometry (see grid.hpp for the convention).
// Used for BEV features, free space, distance maps and labels.
#pragma once

#include <cassert>
#include <vector>

#include "orfield/core/grid.hpp"

namespace orfield::core {

template <class T>
class Grid {
 public:
  Grid() = default;
  explicit Grid(const GridGeometry& geometry, const T& fill = T{})
      : geometry_(geometry), data_(geometry.cellCount(), fill) {}

  const GridGeometry& geometry() const { return geometry_; }
  int rows() const { return geometry_.rows; }
  int cols() const { return geometry_.cols; }
  std::size_t size() const { return data_.size(); }
  bool empty() const { return data_.empty(); }
  bool contains(CellIndex c) const { return geometry_.contains(c); }

  T& at(CellIndex c) {
    assert(contains(c));
    return data_[geometry_.linearIndex(c)];
  }
  const T& at(CellIndex c) const {
    assert(contains(c));
    return data_[geometry_.linearIndex(c)];
  }
  T& at(int row, int col) { return at(CellIndex{row, col}); }
  const T& at(int row, int col) const { return at(CellIndex{row, col}); }

  T* data() { return data_.data(); }
  const T* data() const { return data_.data(); }
  std::vector<T>& values() { return data_; }
  const std::vector<T>& values() const { return data_; }

  void fill(const T& value) { std::fill(data_.begin(), data_.end(), value); }

 private:
  GridGeometry geometry_;
  std::vector<T> data_;
};

}  // namespace orfield::core
