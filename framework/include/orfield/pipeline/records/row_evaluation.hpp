// Row evaluation: the ground-truth future of a frame, cut as the authors' evaluator does, and a
// planned path's metrics under both definitions (paper, arc_length) at every radius of kRadiiM.
// Poses and the truth are in the map frame / ego frame as named; lengths in metres.
#pragma once

#include <deque>

#include "orfield/core/path.hpp"
#include "orfield/core/pose.hpp"
#include "orfield/eval/ground_truth.hpp"
#include "orfield/eval/metrics.hpp"
#include "orfield/export.hpp"
#include "orfield/pipeline/records/result_record.hpp"

namespace orfield::pipeline {

// The ground truth (ego frame) of the current frame: the past ego poses seen so far (map frame),
// the current ego, and the driver's future points (ego frame).
ORFIELD_API core::Path cutGroundTruth(const std::deque<core::Pose2>& past, const core::Pose2& ego,
                                      const core::Path& future_ego,
                                      const eval::GroundTruthParams& params);

// Fills row->paper and row->arc_length for row->path against `truth` (both ego frame) with the
// hit threshold and settings of `metric`; row->times.metrics_ms is the time it took.
ORFIELD_API void scoreRow(const core::Path& truth, const eval::MetricParams& metric,
                          ResultRecord* row);

}  // namespace orfield::pipeline
