// EvaluationSettings: the experiment's `evaluation:` section. Which metric definition fills the
// result table (`paper`, `arc_length`, or `none` for runs without ground truth), how the ground
// truth is cut, the planners' time budget, how many frames get pictures, and the fusion
// parameters. Every key is optional; unknown keys and bad values are errors naming the key.
#pragma once

#include <yaml-cpp/yaml.h>

#include "orfield/core/expected.hpp"
#include "orfield/eval/ground_truth.hpp"
#include "orfield/eval/metrics.hpp"
#include "orfield/export.hpp"

namespace orfield::pipeline {

struct ORFIELD_API EvaluationSettings {
  bool metrics_enabled = true;  // false: `metrics: none` (no ground truth needed)
  eval::MetricParams metric;    // the definition written to results.csv (both go to jsonl)
  eval::GroundTruthParams ground_truth;
  double time_budget_ms = 100.0;  // per planner call
  int viz_every = 0;              // field and path panels every n-th evaluated frame (0 = none)
  int viz_max_frames = 12;        // at most this many frames with panels per run
  YAML::Node fusion;              // eval::FusionParams, read by the runner

  core::Status validate() const;
  // Keys: metrics (paper|arc_length|none), hit_threshold_m, ground_truth {window_half_m,
  // rdp_epsilon_m, uturn_cos}, time_budget_ms, viz_every, viz_max_frames, fusion {...}.
  static core::Expected<EvaluationSettings> fromYaml(const YAML::Node& node);
  // Every key with its value here, fusion with its defaults merged (fromYaml(toYaml()) gives
  // these settings; an invalid fusion map is kept as given).
  YAML::Node toYaml() const;
};

}  // namespace orfield::pipeline
