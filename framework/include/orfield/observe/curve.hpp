// Route curves: the smooth curve a field follows through the local route window, as dense
// samples with unit tangents (ego body frame, metres). `paper_quadratic` is the paper's single
// quadratic Bezier; `piecewise_cubic` passes through every RDP vertex and follows S-bends.
#pragma once

#include <string>
#include <vector>

#include "orfield/core/expected.hpp"
#include "orfield/core/path.hpp"
#include "orfield/export.hpp"

namespace orfield::observe {

enum class CurveKind { kPaperQuadratic, kPiecewiseCubic };

// "paper_quadratic" | "piecewise_cubic"; anything else is an error naming the value.
ORFIELD_API core::Expected<CurveKind> parseCurveKind(const std::string& name);
ORFIELD_API const char* curveKindName(CurveKind kind);  // the name parseCurveKind reads

struct ORFIELD_API CurveParams {
  CurveKind kind = CurveKind::kPaperQuadratic;
  int quadratic_samples = 101;  // paper: t = i / 100, i = 0..100
  double cubic_step_m = 0.16;   // sample spacing of the piecewise cubic [m]
  double rdp_epsilon_m = 1.0;   // vertices of the piecewise cubic

  core::Status validate() const;
};

struct ORFIELD_API SampledCurve {
  std::vector<Eigen::Vector2d> points;    // [m]
  std::vector<Eigen::Vector2d> tangents;  // unit, in the driving direction
  std::vector<Eigen::Vector2d> controls;  // the Bezier control points, for pictures

  bool empty() const { return points.empty(); }
  core::Path path() const { return core::Path{points}; }
};

// Fits the curve to a route window (driving order). Fails on fewer than 2 distinct points.
ORFIELD_API core::Expected<SampledCurve> fitCurve(const core::Path& route,
                                                  const CurveParams& params);

}  // namespace orfield::observe
