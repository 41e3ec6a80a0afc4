#include "orfield/pipeline/records/row_evaluation.hpp"

#include <vector>
#include "../stages/elapsed.hpp"

namespace orfield::pipeline {

core::Path cutGroundTruth(const std::deque<core::Pose2>& past, const core::Pose2& ego,
                          const core::Path& future_ego, const eval::GroundTruthParams& params) {
  std::vector<core::Pose2> poses(past.begin(), past.end());
  const std::size_t index = poses.size();
  poses.push_back(ego);
  for (const Eigen::Vector2d& p : future_ego.points) {
    if (p.norm() < 1e-9) continue;  // the ego itself
    const Eigen::Vector2d m = ego.transform(p);
    poses.push_back({m.x(), m.y(), 0.0});
  }
  return eval::futureTrajectory(poses, index, params);
}

void scoreRow(const core::Path& truth, const eval::MetricParams& metric, ResultRecord* row) {
  const auto t0 = Clock::now();
  eval::MetricParams paper = metric, arc = metric;
  paper.definition = eval::MetricDefinition::kPaper;
  arc.definition = eval::MetricDefinition::kArcLength;
  for (std::size_t k = 0; k < kRadiiM.size(); ++k) {
    row->paper[k] = eval::evaluateAtRadius(row->path, truth, kRadiiM[k], paper);
    row->arc_length[k] = eval::evaluateAtRadius(row->path, truth, kRadiiM[k], arc);
  }
  row->times.metrics_ms = msSince(t0);
}

}  // namespace orfield::pipeline
