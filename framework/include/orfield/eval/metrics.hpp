// Trajectory metrics at a radius R (10 m and 20 m in the paper): ADE, FDE, HitRate and Coverage
// between a planned path and the ground-truth future, both in the ego frame [m]. Two definitions:
// `paper` reproduces the authors' evaluator exactly (21 points on circles k r/20 including the
// origin, radius shrunk to the ground-truth length, short paths extended straight; see
// method-reference §6.3), `arc_length` is the corrected one (both paths resampled by arc length
// at k R/20, k = 1..20; frames whose ground truth is shorter than R are skipped and counted).
#pragma once

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

#include "orfield/core/expected.hpp"
#include "orfield/core/path.hpp"
#include "orfield/export.hpp"

namespace orfield::eval {

enum class MetricDefinition { kPaper, kArcLength };

ORFIELD_API std::string_view metricDefinitionName(MetricDefinition definition);
ORFIELD_API core::Expected<MetricDefinition> parseMetricDefinition(std::string_view name);

struct ORFIELD_API MetricParams {
  MetricDefinition definition = MetricDefinition::kPaper;
  double hit_threshold_m = 2.0;     // HitRate: every sample closer than this [m]
  double trim_resolution_m = 0.16;  // paper: the plan is cut at floor(R/res)*res (9.92 m at 10 m)
  int samples = 20;                 // sample circles (paper) or arc-length stations (arc_length)

  core::Status validate() const;
};

struct MetricResult {
  bool evaluated = false;   // false: skipped (see skip_reason), values are meaningless
  std::string skip_reason;  // e.g. "ground truth 6.1 m is shorter than R = 10 m"
  double ade_m = 0.0;
  double fde_m = 0.0;
  double hit_rate = 0.0;  // 1 or 0 for one frame
  double coverage = 0.0;  // paper: IoU of samples within the threshold; arc_length: their share
};

// Metrics of `predicted` against `ground_truth` at radius `radius_m`; both start at the ego.
ORFIELD_API MetricResult evaluateAtRadius(const core::Path& predicted,
                                          const core::Path& ground_truth, double radius_m,
                                          const MetricParams& params);

// The longest prefix of `path` whose points lie within radius_m of its first point (key_traj).
ORFIELD_API core::Path keyCut(const core::Path& path, double radius_m);

// `path` cut at its first crossing of the circle of radius_m about its first point; the
// crossing replaces the last point. An empty path becomes the single origin point.
ORFIELD_API core::Path trimAtRadius(const core::Path& path, double radius_m);

// The paper's circle samples: the origin, then for k = 1..n the polyline's intersection with the
// circle of radius k r / n about the origin (after extending a polyline that ends inside r
// straight by 2 r). A degenerate polyline gives n + 1 zero points.
ORFIELD_API std::vector<Eigen::Vector2d> circleSamples(const core::Path& path, double r, int n);

// Points at arc length k step along `path`, k = 1..n; past the end the last point is held.
ORFIELD_API std::vector<Eigen::Vector2d> arcLengthSamples(const core::Path& path, double step,
                                                          int n);

}  // namespace orfield::eval
