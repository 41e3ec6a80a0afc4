#include "orfield/plan/field_filters.hpp"

#include <algorithm>
#include <string>
#include <vector>

namespace orfield::plan {
namespace {

// Box mean of one strided line of n values with edge replication, in place (prefix sums).
void boxLine(float* v, int n, int stride, int half, std::vector<double>& prefix) {
  prefix.assign(n + 2 * half + 1, 0.0);
  for (int i = 0; i < n + 2 * half; ++i) {
    const int src = std::clamp(i - half, 0, n - 1);
    prefix[i + 1] = prefix[i] + v[static_cast<std::ptrdiff_t>(src) * stride];
  }
  const double inv = 1.0 / (2 * half + 1);
  for (int i = 0; i < n; ++i) {
    v[static_cast<std::ptrdiff_t>(i) * stride] =
        static_cast<float>((prefix[i + 2 * half + 1] - prefix[i]) * inv);
  }
}

}  // namespace

core::Expected<core::OrField> uniformFilter(const core::OrField& field, int size) {
  if (size < 1 || size % 2 == 0 || size > 255) {
    return core::invalidArgument("uniform filter size = " + std::to_string(size) +
                                 " must be an odd number in [1, 255]");
  }
  if (field.empty()) return core::invalidArgument("uniform filter: the field is empty");
  core::OrField out = field;
  const int rows = field.geometry().rows, cols = field.geometry().cols, half = size / 2;
  float* data = reinterpret_cast<float*>(out.vectors().data());
  std::vector<double> prefix;
  for (int ch = 0; ch < 2; ++ch) {
    for (int r = 0; r < rows; ++r) boxLine(data + 2 * (r * cols) + ch, cols, 2, half, prefix);
    for (int c = 0; c < cols; ++c) boxLine(data + 2 * c + ch, rows, 2 * cols, half, prefix);
  }
  return out;
}

core::GridGeometry halvedGeometry(const core::GridGeometry& geometry) {
  core::GridGeometry h = geometry;
  h.rows = geometry.rows / 2;
  h.cols = geometry.cols / 2;
  h.resolution_m = 2.0 * geometry.resolution_m;
  return h;
}

core::OrField downsampleField2(const core::OrField& field) {
  const core::GridGeometry h = halvedGeometry(field.geometry());
  core::OrField out(h);
  for (int r = 0; r < h.rows; ++r) {
    for (int c = 0; c < h.cols; ++c) {
      out.at({r, c}) = 0.25f * (field.at({2 * r, 2 * c}) + field.at({2 * r, 2 * c + 1}) +
                                field.at({2 * r + 1, 2 * c}) + field.at({2 * r + 1, 2 * c + 1}));
    }
  }
  return out;
}

core::Grid<std::uint8_t> downsampleFreeSpace2(const core::Grid<std::uint8_t>& free) {
  const core::GridGeometry h = halvedGeometry(free.geometry());
  core::Grid<std::uint8_t> out(h, 0);
  for (int r = 0; r < h.rows; ++r) {
    for (int c = 0; c < h.cols; ++c) {
      const int n = (free.at(2 * r, 2 * c) != 0) + (free.at(2 * r, 2 * c + 1) != 0) +
                    (free.at(2 * r + 1, 2 * c) != 0) + (free.at(2 * r + 1, 2 * c + 1) != 0);
      out.at(r, c) = n > 2 ? 1 : 0;
    }
  }
  return out;
}

}  // namespace orfield::plan
