// ParamSets: what choosing a value of an enum parameter sets, from a plugin schema's `sets:` (a
// profile that overrides other parameters, format in docs/config.md). Applied when an
// experiment's defaults are merged, so that the effective config (a run's config.yaml, `orfield
// config print`) shows the values that run. A set value of null means the profile does not use
// the key: it is left out of the effective config.
#pragma once

#include <yaml-cpp/yaml.h>

#include <map>
#include <string>
#include <vector>

#include "orfield/config/param_schema.hpp"
#include "orfield/core/expected.hpp"
#include "orfield/export.hpp"

namespace orfield::config {

struct ParamSets {
  // enum parameter -> its value -> map of the keys that value sets (null: key unused, left out).
  std::map<std::string, std::map<std::string, YAML::Node>> by_param;
  bool empty() const { return by_param.empty(); }
};

// Reads the `sets:` of the top-level parameters of a schema document (the text `schema` was
// parsed from). Errors name `origin`: a set on a parameter without an enum, a value not in the
// enum, a key the schema does not declare or the enum parameter itself, a value of the wrong type.
ORFIELD_API core::Expected<ParamSets> parseParamSets(const std::string& schema_yaml,
                                                     const ParamSchema& schema,
                                                     const std::string& origin);

// Applies the sets chosen by `params` (defaults merged under `user`) to `params`. A key the user
// wrote that the chosen value sets to something else is an issue at the user's node (`file` for
// file:line, `key_path` e.g. "planners.RRT"); a user value equal to the set one is accepted (a
// recorded config re-runs). A key the value leaves out is accepted only at the schema default.
ORFIELD_API std::vector<ValidationIssue> applyParamSets(const ParamSets& sets,
                                                        const ParamSchema& schema,
                                                        const YAML::Node& user, YAML::Node& params,
                                                        const std::string& file,
                                                        const std::string& key_path);

}  // namespace orfield::config
