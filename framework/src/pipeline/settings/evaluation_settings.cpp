#include "orfield/pipeline/settings/evaluation_settings.hpp"

#include "orfield/eval/fusion.hpp"

#include <set>
#include <string>

namespace orfield::pipeline {
namespace {

template <class T>
core::Status readKey(const YAML::Node& node, const std::string& prefix, const std::string& key,
                     T* out) {
  const YAML::Node v = node[key];
  if (!v) return core::Status::ok();
  try {
    *out = v.as<T>();
  } catch (const YAML::Exception&) {
    return core::invalidArgument(prefix + key + " = '" + YAML::Dump(v) + "' has the wrong type");
  }
  return core::Status::ok();
}

core::Status checkKeys(const YAML::Node& node, const std::string& prefix,
                       const std::set<std::string>& known) {
  if (!node.IsMap()) return core::invalidArgument(prefix + " must be a map");
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    if (!known.count(key)) {
      std::string list;
      for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
      return core::invalidArgument(prefix + "." + key + " is not a known key; known keys: " + list);
    }
  }
  return core::Status::ok();
}

}  // namespace

core::Status EvaluationSettings::validate() const {
  ORFIELD_RETURN_IF_ERROR(metric.validate().withContext("evaluation"));
  if (!(ground_truth.window_half_m > 0.0))
    return core::invalidArgument("evaluation.ground_truth.window_half_m must be > 0");
  if (!(ground_truth.rdp_epsilon_m > 0.0))
    return core::invalidArgument("evaluation.ground_truth.rdp_epsilon_m must be > 0");
  if (!(ground_truth.uturn_cos >= -1.0 && ground_truth.uturn_cos <= 1.0))
    return core::invalidArgument("evaluation.ground_truth.uturn_cos must be in [-1, 1]");
  if (!(time_budget_ms > 0.0))
    return core::invalidArgument("evaluation.time_budget_ms = " + std::to_string(time_budget_ms) +
                                 " must be > 0");
  if (viz_every < 0) return core::invalidArgument("evaluation.viz_every must be >= 0");
  if (viz_max_frames < 0) return core::invalidArgument("evaluation.viz_max_frames must be >= 0");
  return core::Status::ok();
}

core::Expected<EvaluationSettings> EvaluationSettings::fromYaml(const YAML::Node& node) {
  EvaluationSettings s;
  if (!node || node.IsNull()) return s;
  ORFIELD_RETURN_IF_ERROR(checkKeys(node, "evaluation",
                                    {"metrics", "hit_threshold_m", "ground_truth", "time_budget_ms",
                                     "viz_every", "viz_max_frames", "fusion"}));
  const std::string p = "evaluation.";
  std::string metrics = "paper";
  ORFIELD_RETURN_IF_ERROR(readKey(node, p, "metrics", &metrics));
  if (metrics == "none") {
    s.metrics_enabled = false;
  } else {
    auto def = eval::parseMetricDefinition(metrics);
    if (!def) {
      return core::invalidArgument("evaluation.metrics = '" + metrics +
                                   "' is not one of: paper, arc_length, none");
    }
    s.metric.definition = def.value();
  }
  ORFIELD_RETURN_IF_ERROR(readKey(node, p, "hit_threshold_m", &s.metric.hit_threshold_m));
  ORFIELD_RETURN_IF_ERROR(readKey(node, p, "time_budget_ms", &s.time_budget_ms));
  ORFIELD_RETURN_IF_ERROR(readKey(node, p, "viz_every", &s.viz_every));
  ORFIELD_RETURN_IF_ERROR(readKey(node, p, "viz_max_frames", &s.viz_max_frames));
  if (const YAML::Node gt = node["ground_truth"]) {
    ORFIELD_RETURN_IF_ERROR(
        checkKeys(gt, "evaluation.ground_truth", {"window_half_m", "rdp_epsilon_m", "uturn_cos"}));
    const std::string q = "evaluation.ground_truth.";
    ORFIELD_RETURN_IF_ERROR(readKey(gt, q, "window_half_m", &s.ground_truth.window_half_m));
    ORFIELD_RETURN_IF_ERROR(readKey(gt, q, "rdp_epsilon_m", &s.ground_truth.rdp_epsilon_m));
    ORFIELD_RETURN_IF_ERROR(readKey(gt, q, "uturn_cos", &s.ground_truth.uturn_cos));
  }
  if (const YAML::Node f = node["fusion"]) {
    if (!f.IsMap()) return core::invalidArgument("evaluation.fusion must be a map");
    s.fusion = YAML::Clone(f);
  }
  ORFIELD_RETURN_IF_ERROR(s.validate());
  return s;
}

YAML::Node EvaluationSettings::toYaml() const {
  YAML::Node n(YAML::NodeType::Map);
  n["metrics"] = metrics_enabled ? std::string(eval::metricDefinitionName(metric.definition))
                                 : std::string("none");
  n["hit_threshold_m"] = metric.hit_threshold_m;
  n["ground_truth"]["window_half_m"] = ground_truth.window_half_m;
  n["ground_truth"]["rdp_epsilon_m"] = ground_truth.rdp_epsilon_m;
  n["ground_truth"]["uturn_cos"] = ground_truth.uturn_cos;
  n["time_budget_ms"] = time_budget_ms;
  n["viz_every"] = viz_every;
  n["viz_max_frames"] = viz_max_frames;
  auto f = eval::FusionParams::fromYaml(fusion);
  n["fusion"] = f ? f->toYaml() : YAML::Clone(fusion);
  return n;
}

}  // namespace orfield::pipeline
