// ParamSchema: a plugin's declared parameters (type, default, range, enum, required), parsed from
// the YAML schema the plugin ships (format in docs/config.md). It validates an experiment's
// parameter block (unknown keys, wrong types and out-of-range values are errors, each naming the
// full key path and file:line) and gives the defaults to merge under it.
#pragma once

#include <yaml-cpp/yaml.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "orfield/core/expected.hpp"
#include "orfield/export.hpp"

namespace orfield::config {

enum class ParamType { kBool, kInt, kDouble, kString, kList, kMap };

struct ParamSchema;

struct ParamSpec {
  std::string name;
  ParamType type = ParamType::kString;
  ParamType item_type = ParamType::kDouble;  // for kList
  YAML::Node default_value;                  // null when there is none
  bool required = false;
  std::optional<double> min;  // numbers and list items, inclusive
  std::optional<double> max;
  std::vector<std::string> enum_values;  // strings (and string list items)
  std::string description;
  std::shared_ptr<const ParamSchema> nested;  // kMap with declared parameters
  bool open = false;                          // kMap that accepts any keys (forwarded verbatim)
  // kString naming a file or folder: the loader resolves a relative value against the
  // experiment's folder and stores it absolute, so that a recorded config re-runs from anywhere.
  bool path = false;
};

// One problem found while validating; where = "file:line:col" or the schema's name.
struct ORFIELD_API ValidationIssue {
  std::string where;
  std::string key_path;
  std::string message;
  std::string toString() const;
};

struct ORFIELD_API ParamSchema {
  std::vector<ParamSpec> params;

  // Parses a schema document; `origin` names it in error messages (e.g. the library file).
  static core::Expected<std::shared_ptr<const ParamSchema>> parse(const std::string& yaml_text,
                                                                  const std::string& origin);

  const ParamSpec* find(const std::string& name) const;

  // The defaults as a YAML map (params without a default are absent).
  YAML::Node defaults() const;

  // Checks `values` (a map or null) against the schema. `file` names the YAML file the nodes came
  // from (for file:line), `key_path` is the path of `values` itself (e.g. "planners.RRT").
  // With check_required, parameters marked required must be present.
  std::vector<ValidationIssue> validate(const YAML::Node& values, const std::string& file,
                                        const std::string& key_path,
                                        bool check_required = true) const;
};

ORFIELD_API const char* paramTypeName(ParamType type);

// Joins issues into one kInvalidArgument Status (one line each); ok when there are none.
ORFIELD_API core::Status issuesToStatus(const std::vector<ValidationIssue>& issues);

}  // namespace orfield::config
