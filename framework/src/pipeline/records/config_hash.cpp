#include "orfield/pipeline/records/config_hash.hpp"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <set>
#include <utility>

namespace orfield::pipeline {
namespace {

std::string scalarText(const std::string& s) {
  double v = 0.0;
  const char* end = s.data() + s.size();
  const auto r = std::from_chars(s.data(), end, v);
  if (s.empty() || r.ec != std::errc() || r.ptr != end) return s;
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string hashOf(const std::string& text) {
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a 64
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

const config::PluginSpec* findSpec(const config::Experiment& e, const std::string& id) {
  if (const config::PluginSpec* f = e.findField(id)) return f;
  return e.findPlanner(id);
}

// Every string scalar of `node` that names another field or planner instance.
void namedInstances(const config::Experiment& e, const YAML::Node& node,
                    std::set<std::string>* out) {
  if (node.IsScalar()) {
    if (findSpec(e, node.Scalar())) out->insert(node.Scalar());
  } else if (node.IsMap()) {
    for (const auto& kv : node) namedInstances(e, kv.second, out);
  } else if (node.IsSequence()) {
    for (const auto& v : node) namedInstances(e, v, out);
  }
}

// The instance's type and parameters, then those of the instances it names (each once).
std::string definitionText(const config::Experiment& e, const std::string& id,
                           std::set<std::string>* seen) {
  const config::PluginSpec* spec = findSpec(e, id);
  if (!spec) return id;  // `none`
  if (!seen->insert(id).second) return "";
  std::string text = id + "=" + spec->type + canonicalYaml(spec->params);
  std::set<std::string> named;
  namedInstances(e, spec->params, &named);
  for (const std::string& other : named) {
    if (other != id) text += ";" + definitionText(e, other, seen);
  }
  return text;
}

// An absent section is an empty one (both mean the defaults).
std::string sectionText(const YAML::Node& section) {
  if (!section || section.IsNull()) return "{}";
  return canonicalYaml(section);
}

std::string evaluationText(const YAML::Node& evaluation) {
  if (!evaluation || !evaluation.IsMap()) return sectionText(evaluation);
  YAML::Node rows(YAML::NodeType::Map);
  for (const auto& kv : evaluation) {
    const std::string key = kv.first.as<std::string>();
    if (key != "viz_every" && key != "viz_max_frames" && key != "fusion") rows[key] = kv.second;
  }
  return canonicalYaml(rows);
}

}  // namespace

std::string canonicalYaml(const YAML::Node& node) {
  if (!node || node.IsNull()) return "~";
  if (node.IsScalar()) return scalarText(node.Scalar());
  std::string out;
  if (node.IsSequence()) {
    out = "[";
    for (const auto& v : node) out += canonicalYaml(v) + ",";
    return out + "]";
  }
  std::vector<std::pair<std::string, std::string>> items;
  for (const auto& kv : node) items.emplace_back(kv.first.Scalar(), canonicalYaml(kv.second));
  std::sort(items.begin(), items.end());
  out = "{";
  for (const auto& [k, v] : items) out += k + ":" + v + ",";
  return out + "}";
}

std::vector<PairConfigHash> pairConfigHashes(const config::Experiment& experiment,
                                             const Pairs& pairs) {
  const std::string observation = hashOf(sectionText(experiment.observation));
  const std::string evaluation = hashOf(evaluationText(experiment.evaluation));
  const std::string seed = hashOf(std::to_string(experiment.seed));
  std::vector<PairConfigHash> out;
  for (const auto& [field, planner] : pairs) {
    std::set<std::string> seen_field, seen_planner;
    out.push_back({hashOf(definitionText(experiment, field, &seen_field)),
                   hashOf(definitionText(experiment, planner, &seen_planner)), observation,
                   evaluation, seed});
  }
  return out;
}

core::Status checkSameConfig(const std::vector<PairConfigHash>& before,
                             const std::vector<PairConfigHash>& now, const Pairs& pairs,
                             const std::string& origin, const std::string& fix) {
  if (before.size() != now.size()) {
    return core::failedPrecondition(origin + " holds config hashes of " +
                                    std::to_string(before.size()) + " pairs, this run has " +
                                    std::to_string(now.size()) + "; " + fix);
  }
  for (std::size_t i = 0; i < now.size(); ++i) {
    if (before[i] == now[i]) continue;
    const auto& [field, planner] = pairs[i];
    std::vector<std::string> changed;
    if (before[i].field != now[i].field)
      changed.push_back("field '" + field + "' (its parameters)");
    if (before[i].planner != now[i].planner) {
      changed.push_back("planner '" + planner + "' (its parameters)");
    }
    if (before[i].observation != now[i].observation) changed.push_back("observation: settings");
    if (before[i].evaluation != now[i].evaluation) changed.push_back("evaluation: settings");
    if (before[i].seed != now[i].seed) changed.push_back("seed");
    std::string list;
    for (const std::string& c : changed) list += (list.empty() ? "" : ", ") + c;
    return core::failedPrecondition(
        origin + ": the config changed since these rows were written: pair " + std::to_string(i) +
        " (" + config::Experiment::methodName(field, planner) + "): " + list + "; " + fix);
  }
  return core::Status::ok();
}

}  // namespace orfield::pipeline
