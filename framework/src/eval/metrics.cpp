#include "orfield/eval/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace orfield::eval {

using core::Path;
using Eigen::Vector2d;

std::string_view metricDefinitionName(MetricDefinition d) {
  return d == MetricDefinition::kPaper ? "paper" : "arc_length";
}

core::Expected<MetricDefinition> parseMetricDefinition(std::string_view name) {
  if (name == "paper") return MetricDefinition::kPaper;
  if (name == "arc_length") return MetricDefinition::kArcLength;
  return core::invalidArgument("metrics '" + std::string(name) +
                               "' is not one of paper, arc_length");
}

core::Status MetricParams::validate() const {
  if (!(hit_threshold_m > 0.0)) {
    return core::invalidArgument("hit_threshold_m = " + std::to_string(hit_threshold_m) +
                                 " must be > 0");
  }
  if (!(trim_resolution_m > 0.0)) {
    return core::invalidArgument("trim_resolution_m = " + std::to_string(trim_resolution_m) +
                                 " must be > 0");
  }
  if (samples < 1 || samples > 1000) {
    return core::invalidArgument("samples = " + std::to_string(samples) + " must be in [1, 1000]");
  }
  return core::Status::ok();
}

Path keyCut(const Path& path, double radius_m) {
  Path out;
  if (path.empty()) return out;
  const Vector2d origin = path.points.front();
  for (const Vector2d& p : path.points) {
    if ((p - origin).norm() > radius_m) break;
    out.points.push_back(p);
  }
  return out;
}

namespace {

// Roots t of |a + t (b - a) - c|^2 = r^2; nullopt when the line misses the circle.
std::optional<std::pair<double, double>> circleRoots(const Vector2d& a, const Vector2d& b,
                                                     const Vector2d& c, double r) {
  const Vector2d d = b - a, f = a - c;
  const double qa = d.squaredNorm();
  if (qa <= 0.0) return std::nullopt;
  const double qb = 2.0 * f.dot(d), qc = f.squaredNorm() - r * r;
  const double disc = qb * qb - 4.0 * qa * qc;
  if (disc < 0.0) return std::nullopt;
  const double s = std::sqrt(disc);
  return std::make_pair((-qb - s) / (2.0 * qa), (-qb + s) / (2.0 * qa));
}

bool degenerate(const Path& path) { return path.size() < 2 || path.lengthM() <= 0.0; }

}  // namespace

Path trimAtRadius(const Path& path, double radius_m) {
  Path out;
  if (path.empty()) {
    out.points.emplace_back(0.0, 0.0);
    return out;
  }
  const Vector2d c = path.points.front();
  out.points.push_back(c);
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Vector2d a = path.points[i - 1], b = path.points[i];
    if ((b - c).norm() >= radius_m) {
      const auto roots = circleRoots(a, b, c, radius_m);
      double t = 1.0;
      if (roots) t = std::clamp(roots->second, 0.0, 1.0);
      out.points.push_back(a + t * (b - a));
      return out;
    }
    out.points.push_back(b);
  }
  return out;
}

std::vector<Vector2d> circleSamples(const Path& input, double r, int n) {
  std::vector<Vector2d> out(static_cast<std::size_t>(n) + 1, Vector2d::Zero());
  if (degenerate(input) || !(r > 0.0)) return out;
  Path path = input;
  if (path.points.back().norm() < r) {
    // Extend straight along the last non-zero segment by 2 r.
    for (std::size_t i = path.size() - 1; i > 0; --i) {
      const Vector2d d = path.points[i] - path.points[i - 1];
      if (d.norm() > 0.0) {
        path.points.push_back(path.points.back() + d.normalized() * (2.0 * r));
        break;
      }
    }
  }
  const Vector2d origin = Vector2d::Zero();
  for (int k = 1; k <= n; ++k) {
    const double rho = k * r / n;
    std::optional<Vector2d> hit;
    double best_gap = std::numeric_limits<double>::infinity();
    Vector2d fallback = path.points.back();
    for (std::size_t i = 1; i < path.size() && !hit; ++i) {
      const Vector2d a = path.points[i - 1], b = path.points[i];
      const auto roots = circleRoots(a, b, origin, rho);
      if (!roots) continue;
      const auto [t0, t1] = *roots;
      const bool v0 = t0 >= 0.0 && t0 <= 1.0, v1 = t1 >= 0.0 && t1 <= 1.0;
      if (v1) {
        hit = a + t1 * (b - a);  // the larger valid root
      } else if (v0) {
        hit = a + t0 * (b - a);
      } else {
        for (double t : {t0, t1}) {
          if (std::abs(t - 0.5) < best_gap)
            best_gap = std::abs(t - 0.5), fallback = a + t * (b - a);
        }
      }
    }
    out[static_cast<std::size_t>(k)] = hit ? *hit : fallback;
  }
  return out;
}

std::vector<Vector2d> arcLengthSamples(const Path& path, double step, int n) {
  std::vector<Vector2d> out;
  if (path.empty()) return std::vector<Vector2d>(static_cast<std::size_t>(n), Vector2d::Zero());
  std::size_t seg = 1;
  double walked = 0.0;  // arc length at path.points[seg - 1]
  for (int k = 1; k <= n; ++k) {
    const double s = k * step;
    while (seg < path.size() && walked + (path.points[seg] - path.points[seg - 1]).norm() < s) {
      walked += (path.points[seg] - path.points[seg - 1]).norm();
      ++seg;
    }
    if (seg >= path.size()) {
      out.push_back(path.points.back());
      continue;
    }
    const Vector2d a = path.points[seg - 1], b = path.points[seg];
    const double len = (b - a).norm();
    out.push_back(len > 0.0 ? a + (b - a) * ((s - walked) / len) : b);
  }
  return out;
}

MetricResult evaluateAtRadius(const Path& predicted, const Path& ground_truth, double radius_m,
                              const MetricParams& params) {
  MetricResult result;
  const double thr = params.hit_threshold_m;
  std::vector<double> d;
  if (params.definition == MetricDefinition::kPaper) {
    const Path gt = keyCut(ground_truth, radius_m);
    const double trim =
        std::floor(radius_m / params.trim_resolution_m + 1e-9) * params.trim_resolution_m;
    const Path pred = trimAtRadius(predicted, trim);
    const double r = gt.empty() ? 0.0 : gt.points.back().norm();
    const auto p = circleSamples(pred, r, params.samples);
    const auto g = circleSamples(gt, r, params.samples);
    for (std::size_t k = 0; k < p.size(); ++k) d.push_back((p[k] - g[k]).norm());
    const double within =
        static_cast<double>(std::count_if(d.begin(), d.end(), [&](double v) { return v <= thr; }));
    result.coverage = within / (2.0 * d.size() - within);
  } else {
    if (ground_truth.lengthM() < radius_m) {
      result.skip_reason = "ground truth " + std::to_string(ground_truth.lengthM()) +
                           " m is shorter than R = " + std::to_string(radius_m) + " m";
      return result;
    }
    const double step = radius_m / params.samples;
    const auto p = arcLengthSamples(predicted, step, params.samples);
    const auto g = arcLengthSamples(ground_truth, step, params.samples);
    for (std::size_t k = 0; k < p.size(); ++k) d.push_back((p[k] - g[k]).norm());
    const double within =
        static_cast<double>(std::count_if(d.begin(), d.end(), [&](double v) { return v <= thr; }));
    result.coverage = within / static_cast<double>(d.size());
  }
  double sum = 0.0, worst = 0.0;
  for (double v : d) sum += v, worst = std::max(worst, v);
  result.evaluated = true;
  result.ade_m = sum / static_cast<double>(d.size());
  result.fde_m = d.back();
  result.hit_rate = worst < thr ? 1.0 : 0.0;
  return result;
}

}  // namespace orfield::eval
