#include "orfield/eval/coverage.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <unordered_map>
#include <utility>

namespace orfield::eval {
namespace {

using Eigen::Vector2d;

constexpr double kSlackM = 1e-6;  // distance comparisons forgive this much rounding [m]
constexpr double kInf = std::numeric_limits<double>::infinity();

// A uniform grid of square cells of `cell_m`, each holding item indices.
class CellGrid {
 public:
  explicit CellGrid(double cell_m) : cell_m_(cell_m) {}

  void insert(const Vector2d& lo, const Vector2d& hi, int item) {
    const auto [c0, r0] = cellOf(lo);
    const auto [c1, r1] = cellOf(hi);
    for (std::int64_t r = r0; r <= r1; ++r) {
      for (std::int64_t c = c0; c <= c1; ++c) cells_[key(c, r)].push_back(item);
    }
  }

  // Calls f(item) for every item in a cell that touches the square of half-size `radius` around
  // p (an item may come more than once).
  template <class F>
  void forEachNear(const Vector2d& p, double radius, F&& f) const {
    const Vector2d d = Vector2d::Constant(radius);
    const auto [c0, r0] = cellOf(p - d);
    const auto [c1, r1] = cellOf(p + d);
    for (std::int64_t r = r0; r <= r1; ++r) {
      for (std::int64_t c = c0; c <= c1; ++c) {
        const auto it = cells_.find(key(c, r));
        if (it == cells_.end()) continue;
        for (int item : it->second) f(item);
      }
    }
  }

 private:
  std::pair<std::int64_t, std::int64_t> cellOf(const Vector2d& p) const {
    return {static_cast<std::int64_t>(std::floor(p.x() / cell_m_)),
            static_cast<std::int64_t>(std::floor(p.y() / cell_m_))};
  }
  static std::uint64_t key(std::int64_t c, std::int64_t r) {
    return (static_cast<std::uint64_t>(c) << 32) ^ static_cast<std::uint64_t>(r & 0xffffffff);
  }

  double cell_m_;
  std::unordered_map<std::uint64_t, std::vector<int>> cells_;
};

double segmentDistance(const Vector2d& p, const Vector2d& a, const Vector2d& b) {
  const Vector2d d = b - a;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (a + t * d - p).norm();
}

// The driven trajectory as segments (a lone finite point is a segment of length 0).
std::vector<std::pair<Vector2d, Vector2d>> drivenSegments(const core::Path& driven) {
  std::vector<std::pair<Vector2d, Vector2d>> segments;
  const auto& pts = driven.points;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (!pts[i].allFinite()) continue;
    const bool prev = i > 0 && pts[i - 1].allFinite();
    const bool next = i + 1 < pts.size() && pts[i + 1].allFinite();
    if (next) {
      segments.emplace_back(pts[i], pts[i + 1]);
    } else if (!prev) {
      segments.emplace_back(pts[i], pts[i]);
    }
  }
  return segments;
}

// Each segment is cut into pieces no longer than a cell, so that a long diagonal segment fills
// only the cells along it.
CellGrid segmentGrid(const std::vector<std::pair<Vector2d, Vector2d>>& segments, double cell_m) {
  CellGrid grid(cell_m);
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const auto& [a, b] = segments[i];
    const int pieces = std::max(1, static_cast<int>(std::ceil((b - a).norm() / cell_m)));
    for (int k = 0; k < pieces; ++k) {
      const Vector2d p = a + (b - a) * (static_cast<double>(k) / pieces);
      const Vector2d q = a + (b - a) * (static_cast<double>(k + 1) / pieces);
      grid.insert(p.cwiseMin(q), p.cwiseMax(q), static_cast<int>(i));
    }
  }
  return grid;
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

core::Status DedupParams::validate() const {
  if (!std::isfinite(spacing_m) || !(spacing_m > 0.0)) {
    return core::invalidArgument("spacing_m = " + number(spacing_m) + " must be finite and > 0");
  }
  if (!std::isfinite(dedup_radius_m) || !(dedup_radius_m > 0.0)) {
    return core::invalidArgument("dedup_radius_m = " + number(dedup_radius_m) +
                                 " must be finite and > 0");
  }
  return core::Status::ok();
}

core::Expected<core::Path> deduplicateReference(const core::Path& reference,
                                                const DedupParams& params) {
  ORFIELD_RETURN_IF_ERROR(params.validate().withContext("deduplicateReference"));
  core::Path finite;
  for (const Vector2d& p : reference.points) {
    if (p.allFinite()) finite.points.push_back(p);
  }
  const core::Path resampled = core::resampleByArcLength(finite, params.spacing_m);
  const double radius = params.dedup_radius_m - kSlackM;
  CellGrid grid(params.dedup_radius_m);
  core::Path kept;
  for (const Vector2d& p : resampled.points) {
    bool duplicate = false;
    grid.forEachNear(p, radius, [&](int k) {
      duplicate = duplicate || (kept.points[static_cast<std::size_t>(k)] - p).norm() < radius;
    });
    if (duplicate) continue;
    grid.insert(p, p, static_cast<int>(kept.points.size()));
    kept.points.push_back(p);
  }
  return kept;
}

std::vector<double> distancesToDriven(const core::Path& kept_points, const core::Path& driven,
                                      double cutoff_m) {
  std::vector<double> out(kept_points.size(), kInf);
  const auto segments = drivenSegments(driven);
  if (segments.empty() || !(cutoff_m >= 0.0) || !std::isfinite(cutoff_m)) return out;
  const CellGrid grid = segmentGrid(segments, std::max(cutoff_m, 0.5));
  for (std::size_t i = 0; i < kept_points.size(); ++i) {
    const Vector2d& p = kept_points.points[i];
    if (!p.allFinite()) continue;
    double best = kInf;
    grid.forEachNear(p, cutoff_m + kSlackM, [&](int s) {
      const auto& [a, b] = segments[static_cast<std::size_t>(s)];
      best = std::min(best, segmentDistance(p, a, b));
    });
    if (best <= cutoff_m + kSlackM) out[i] = best;
  }
  return out;
}

double coverageAt(const core::Path& kept_points, const core::Path& driven, double r_m) {
  if (kept_points.empty() || !(r_m >= 0.0) || !std::isfinite(r_m)) return 0.0;
  const std::vector<double> d = distancesToDriven(kept_points, driven, r_m);
  const auto covered =
      std::count_if(d.begin(), d.end(), [&](double v) { return v <= r_m + kSlackM; });
  return static_cast<double>(covered) / static_cast<double>(kept_points.size());
}

core::Expected<std::vector<double>> coverageRadii(double r_min_m, double r_max_m, double step_m) {
  const std::string where =
      "coverageRadii(" + number(r_min_m) + ", " + number(r_max_m) + ", " + number(step_m) + "): ";
  if (!std::isfinite(r_min_m) || !(r_min_m >= 0.0)) {
    return core::invalidArgument(where + "r_min_m must be finite and >= 0");
  }
  if (!std::isfinite(r_max_m) || !(r_max_m >= r_min_m)) {
    return core::invalidArgument(where + "r_max_m must be finite and >= r_min_m");
  }
  if (!std::isfinite(step_m) || !(step_m > 0.0)) {
    return core::invalidArgument(where + "step_m must be finite and > 0");
  }
  // The count from the span, forgiving rounding (3.0 / 0.1 = 29.999999999999996).
  const double span = (r_max_m - r_min_m) / step_m;
  if (span > 1e5) return core::invalidArgument(where + "more than 100000 radii");
  const auto n = static_cast<int>(std::floor(span + 1e-9));
  std::vector<double> radii;
  radii.reserve(static_cast<std::size_t>(n) + 1);
  for (int i = 0; i <= n; ++i) radii.push_back(r_min_m + i * step_m);
  if (std::abs(radii.back() - r_max_m) <= 1e-9 * std::max(1.0, r_max_m)) radii.back() = r_max_m;
  return radii;
}

core::Expected<std::vector<double>> coverageCurve(const core::Path& kept_points,
                                                  const core::Path& driven, double r_min_m,
                                                  double r_max_m, double step_m) {
  auto radii = coverageRadii(r_min_m, r_max_m, step_m);
  if (!radii) return radii.status();
  std::vector<double> curve(radii->size(), 0.0);
  if (kept_points.empty()) return curve;
  std::vector<double> d = distancesToDriven(kept_points, driven, radii->back());
  std::sort(d.begin(), d.end());
  for (std::size_t i = 0; i < curve.size(); ++i) {
    const auto covered = std::upper_bound(d.begin(), d.end(), (*radii)[i] + kSlackM) - d.begin();
    curve[i] = static_cast<double>(covered) / static_cast<double>(kept_points.size());
  }
  return curve;
}

}  // namespace orfield::eval
