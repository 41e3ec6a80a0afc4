#include "orfield/plan/bezier.hpp"

#include <algorithm>

namespace orfield::plan {

core::Path sampleBezier(const CubicBezier& curve, int segments) {
  segments = std::max(segments, 1);
  core::Path path;
  path.points.reserve(segments + 1);
  for (int i = 0; i <= segments; ++i)
    path.points.push_back(curve.at(static_cast<double>(i) / segments));
  return path;
}

}  // namespace orfield::plan
