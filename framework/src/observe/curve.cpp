#include "orfield/observe/curve.hpp"

#include <algorithm>
#include <cmath>

#include "orfield/observe/route_window.hpp"

namespace orfield::observe {

core::Expected<CurveKind> parseCurveKind(const std::string& name) {
  if (name == "paper_quadratic") return CurveKind::kPaperQuadratic;
  if (name == "piecewise_cubic") return CurveKind::kPiecewiseCubic;
  return core::invalidArgument("curve = '" + name +
                               "' is not one of: paper_quadratic, piecewise_cubic");
}

const char* curveKindName(CurveKind kind) {
  return kind == CurveKind::kPiecewiseCubic ? "piecewise_cubic" : "paper_quadratic";
}

core::Status CurveParams::validate() const {
  if (quadratic_samples < 2 || quadratic_samples > 100000) {
    return core::invalidArgument("curve.quadratic_samples = " + std::to_string(quadratic_samples) +
                                 " must be within [2, 100000]");
  }
  if (!(cubic_step_m > 0.0 && cubic_step_m <= 10.0)) {
    return core::invalidArgument("curve.cubic_step_m = " + std::to_string(cubic_step_m) +
                                 " must be in (0, 10] m");
  }
  if (!(rdp_epsilon_m > 0.0 && rdp_epsilon_m <= 100.0)) {
    return core::invalidArgument("curve.rdp_epsilon_m = " + std::to_string(rdp_epsilon_m) +
                                 " must be in (0, 100] m");
  }
  return core::Status::ok();
}

namespace {

void pushSample(SampledCurve* out, const Eigen::Vector2d& p, const Eigen::Vector2d& d) {
  const double n = d.norm();
  if (!(n > 1e-12)) return;  // the paper drops zero-length tangents
  out->points.push_back(p);
  out->tangents.push_back(d / n);
}

SampledCurve paperQuadratic(const std::vector<Eigen::Vector2d>& r, int samples) {
  const Eigen::Vector2d p0 = r.front(), p2 = r.back();
  // P1: the route point farthest from the chord (from P0 when the chord is degenerate).
  const Eigen::Vector2d chord = p2 - p0;
  const double len = chord.norm();
  double best = -1.0;
  Eigen::Vector2d p1 = 0.5 * (p0 + p2);
  for (const Eigen::Vector2d& p : r) {
    const Eigen::Vector2d v = p - p0;
    const double d = len > 1e-9 ? std::abs(chord.x() * v.y() - chord.y() * v.x()) / len : v.norm();
    if (d > best) best = d, p1 = p;
  }
  SampledCurve out;
  out.controls = {p0, p1, p2};
  for (int i = 0; i < samples; ++i) {
    const double t = static_cast<double>(i) / (samples - 1);
    const Eigen::Vector2d p = (1 - t) * (1 - t) * p0 + 2 * (1 - t) * t * p1 + t * t * p2;
    const Eigen::Vector2d d = 2 * (1 - t) * (p1 - p0) + 2 * t * (p2 - p1);
    pushSample(&out, p, d);
  }
  return out;
}

SampledCurve piecewiseCubic(const std::vector<Eigen::Vector2d>& r, double step_m, double eps) {
  std::vector<Eigen::Vector2d> v;
  for (std::size_t i : rdpIndices(r, eps)) {
    if (v.empty() || (r[i] - v.back()).norm() > 1e-9) v.push_back(r[i]);
  }
  SampledCurve out;
  if (v.size() < 2) return out;
  // Vertex tangents: bisector of the adjacent unit segment directions (ends: the segment).
  const std::size_t n = v.size();
  std::vector<Eigen::Vector2d> t(n);
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::Vector2d d = Eigen::Vector2d::Zero();
    if (i > 0) d += (v[i] - v[i - 1]).normalized();
    if (i + 1 < n) d += (v[i + 1] - v[i]).normalized();
    t[i] = d.norm() > 1e-9 ? Eigen::Vector2d(d.normalized())
                           : Eigen::Vector2d((v[i] - v[i - 1]).normalized());  // U-turn vertex
  }
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double len = (v[i + 1] - v[i]).norm();
    const Eigen::Vector2d b0 = v[i], b1 = v[i] + t[i] * len / 3.0;
    const Eigen::Vector2d b2 = v[i + 1] - t[i + 1] * len / 3.0, b3 = v[i + 1];
    if (i == 0) out.controls.push_back(b0);
    out.controls.insert(out.controls.end(), {b1, b2, b3});
    const int steps = std::max(2, static_cast<int>(std::ceil(len / step_m)));
    for (int k = (i == 0 ? 0 : 1); k <= steps; ++k) {
      const double s = static_cast<double>(k) / steps, u = 1.0 - s;
      const Eigen::Vector2d p =
          u * u * u * b0 + 3 * u * u * s * b1 + 3 * u * s * s * b2 + s * s * s * b3;
      const Eigen::Vector2d d =
          3 * u * u * (b1 - b0) + 6 * u * s * (b2 - b1) + 3 * s * s * (b3 - b2);
      pushSample(&out, p, d);
    }
  }
  return out;
}

}  // namespace

core::Expected<SampledCurve> fitCurve(const core::Path& route, const CurveParams& params) {
  ORFIELD_RETURN_IF_ERROR(params.validate());
  std::vector<Eigen::Vector2d> r;
  for (const Eigen::Vector2d& p : route.points) {
    if (!p.allFinite()) return core::invalidArgument("curve: the route has a non-finite point");
    if (r.empty() || (p - r.back()).norm() > 1e-9) r.push_back(p);
  }
  if (r.size() < 2) {
    return core::invalidArgument("curve: the route window needs >= 2 distinct points, has " +
                                 std::to_string(r.size()));
  }
  SampledCurve out = params.kind == CurveKind::kPaperQuadratic
                         ? paperQuadratic(r, params.quadratic_samples)
                         : piecewiseCubic(r, params.cubic_step_m, params.rdp_epsilon_m);
  if (out.empty()) return core::invalidArgument("curve: the fit produced no samples");
  return out;
}

}  // namespace orfield::observe
