#include "orfield/config/param_sets.hpp"

#include <cmath>

#include "orfield/config/yaml_util.hpp"

namespace orfield::config {

using core::Expected;
using core::Status;

namespace {

// Two scalar values of a parameter of `type` mean the same (1.98 and 1.980, true and yes).
bool sameValue(ParamType type, const YAML::Node& a, const YAML::Node& b) {
  if (!a.IsScalar() || !b.IsScalar()) return false;
  try {
    switch (type) {
      case ParamType::kBool:
        return a.as<bool>() == b.as<bool>();
      case ParamType::kInt:
        return a.as<long long>() == b.as<long long>();
      case ParamType::kDouble: {
        const double x = a.as<double>(), y = b.as<double>();
        return std::abs(x - y) <= 1e-12 * std::max(1.0, std::max(std::abs(x), std::abs(y)));
      }
      default:
        return a.Scalar() == b.Scalar();
    }
  } catch (const YAML::Exception&) {
    return false;
  }
}

Status parseOneSet(const ParamSchema& schema, const ParamSpec& spec, const YAML::Node& node,
                   const std::string& origin, std::map<std::string, YAML::Node>* out) {
  const std::string at = origin + ": " + spec.name + ".sets";
  if (spec.type != ParamType::kString || spec.enum_values.empty()) {
    return core::invalidArgument(at + ": 'sets' needs a string parameter with an enum");
  }
  if (!node.IsMap()) return core::invalidArgument(at + ": must map enum values to maps");
  for (const auto& kv : node) {
    const std::string value = kv.first.as<std::string>();
    const std::string vat = at + "." + value;
    bool known = false;
    for (const std::string& e : spec.enum_values) known = known || e == value;
    if (!known) return core::invalidArgument(vat + ": '" + value + "' is not in the enum");
    if (!kv.second.IsMap()) return core::invalidArgument(vat + ": must be a map of parameters");
    YAML::Node given(YAML::NodeType::Map);
    for (const auto& set : kv.second) {
      const std::string key = set.first.as<std::string>();
      const ParamSpec* target = schema.find(key);
      if (target == nullptr || key == spec.name || target->type == ParamType::kMap ||
          target->type == ParamType::kList) {
        return core::invalidArgument(
            vat + "." + key + ": not a scalar parameter of this schema (or the enum itself)");
      }
      if (!set.second.IsNull()) given[key] = set.second;
    }
    const auto issues = schema.validate(given, origin, spec.name + ".sets." + value, false);
    ORFIELD_RETURN_IF_ERROR(issuesToStatus(issues));
    (*out)[value] = YAML::Clone(kv.second);
  }
  return Status::ok();
}

// One key the chosen value sets: the user's value must agree; the effective one becomes the set
// one (or leaves, for null).
void applyOne(const ParamSpec& target, const std::string& chooser, const std::string& choice,
              const YAML::Node& set_value, const YAML::Node& user, YAML::Node& params,
              const std::string& file, const std::string& key_path,
              std::vector<ValidationIssue>& issues) {
  const std::string& key = target.name;
  const YAML::Node mine = user.IsMap() ? user[key] : YAML::Node();
  if (mine) {
    const YAML::Node& expected = set_value.IsNull() ? target.default_value : set_value;
    if (!sameValue(target.type, mine, expected)) {
      const std::string what = set_value.IsNull() ? std::string("not used by ")
                                                  : "set to " + set_value.Scalar() + " by ";
      issues.push_back(
          {locationOf(mine, file), key_path.empty() ? key : key_path + "." + key,
           what + chooser + " " + choice + "; use " + chooser + ": custom to choose it"});
      return;
    }
  }
  if (set_value.IsNull()) {
    params.remove(key);
  } else {
    params[key] = YAML::Clone(set_value);
  }
}

}  // namespace

Expected<ParamSets> parseParamSets(const std::string& schema_yaml, const ParamSchema& schema,
                                   const std::string& origin) {
  ParamSets sets;
  auto doc = loadYamlString(schema_yaml, origin);
  if (!doc) return doc.status();
  if (!doc->IsMap() || !(*doc)["parameters"].IsMap()) return sets;
  try {
    for (const auto& kv : (*doc)["parameters"]) {
      if (!kv.second.IsMap() || !kv.second["sets"]) continue;
      const ParamSpec* spec = schema.find(kv.first.as<std::string>());
      if (spec == nullptr) continue;
      ORFIELD_RETURN_IF_ERROR(
          parseOneSet(schema, *spec, kv.second["sets"], origin, &sets.by_param[spec->name]));
    }
  } catch (const YAML::Exception& e) {
    return core::invalidArgument(origin + ": malformed 'sets': " + e.what());
  }
  return sets;
}

std::vector<ValidationIssue> applyParamSets(const ParamSets& sets, const ParamSchema& schema,
                                            const YAML::Node& user, YAML::Node& params,
                                            const std::string& file, const std::string& key_path) {
  std::vector<ValidationIssue> issues;
  for (const auto& [chooser, by_value] : sets.by_param) {
    const YAML::Node chosen = params[chooser];
    if (!chosen || !chosen.IsScalar()) continue;
    const auto found = by_value.find(chosen.Scalar());
    if (found == by_value.end()) continue;
    for (const auto& kv : found->second) {
      const ParamSpec* target = schema.find(kv.first.as<std::string>());
      if (target == nullptr) continue;  // parseParamSets checked the keys
      applyOne(*target, chooser, found->first, kv.second, user, params, file, key_path, issues);
    }
  }
  return issues;
}

}  // namespace orfield::config
