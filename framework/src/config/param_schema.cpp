#include "orfield/config/param_schema.hpp"

#include <cmath>
#include <sstream>

#include "orfield/config/yaml_util.hpp"

namespace orfield::config {

using core::Expected;
using core::Status;

const char* paramTypeName(ParamType type) {
  switch (type) {
    case ParamType::kBool:
      return "bool";
    case ParamType::kInt:
      return "int";
    case ParamType::kDouble:
      return "double";
    case ParamType::kString:
      return "string";
    case ParamType::kList:
      return "list";
    case ParamType::kMap:
      return "map";
  }
  return "?";
}

std::string ValidationIssue::toString() const {
  std::string s = where;
  if (!key_path.empty()) s += (s.empty() ? "" : ": ") + key_path;
  return s + ": " + message;
}

Status issuesToStatus(const std::vector<ValidationIssue>& issues) {
  if (issues.empty()) return Status::ok();
  std::string message = std::to_string(issues.size()) + " problem(s):";
  for (const ValidationIssue& issue : issues) message += "\n  " + issue.toString();
  return core::invalidArgument(message);
}

namespace {

std::optional<ParamType> parseType(const std::string& name) {
  if (name == "bool") return ParamType::kBool;
  if (name == "int") return ParamType::kInt;
  if (name == "double") return ParamType::kDouble;
  if (name == "string") return ParamType::kString;
  if (name == "list") return ParamType::kList;
  if (name == "map") return ParamType::kMap;
  return std::nullopt;
}

std::string scalarText(const YAML::Node& node) {
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a map";
  return "null";
}

Expected<std::shared_ptr<const ParamSchema>> parseParameters(const YAML::Node& params,
                                                             const std::string& origin,
                                                             const std::string& path);

Expected<ParamSpec> parseSpec(const std::string& name, const YAML::Node& node,
                              const std::string& origin, const std::string& path) {
  auto bad = [&](const std::string& what) {
    return core::invalidArgument(origin + ": " + path + ": " + what);
  };
  if (!node.IsMap())
    return bad("each parameter must be a map with at least 'type' and 'description'");
  ParamSpec spec;
  spec.name = name;
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    if (key != "type" && key != "default" && key != "required" && key != "min" && key != "max" &&
        key != "enum" && key != "description" && key != "items" && key != "parameters" &&
        key != "open" && key != "path" && key != "sets") {
      return bad("unknown schema key '" + key +
                 "' (allowed: type, default, required, min, max, enum, description, items, "
                 "parameters, open, path, sets)");
    }
  }
  if (!node["type"]) return bad("missing 'type'");
  const auto type = parseType(node["type"].as<std::string>());
  if (!type)
    return bad("type '" + node["type"].as<std::string>() +
               "' is not one of bool, int, double, string, list, map");
  spec.type = *type;
  if (!node["description"] || node["description"].as<std::string>().empty()) {
    return bad("missing 'description' (say what it is and its unit)");
  }
  spec.description = node["description"].as<std::string>();
  try {
    if (node["required"]) spec.required = node["required"].as<bool>();
    if (node["min"]) spec.min = node["min"].as<double>();
    if (node["max"]) spec.max = node["max"].as<double>();
    if (node["open"]) spec.open = node["open"].as<bool>();
    if (node["path"]) spec.path = node["path"].as<bool>();
    if (node["enum"]) {
      for (const auto& v : node["enum"]) spec.enum_values.push_back(v.as<std::string>());
    }
    if (node["items"]) {
      const auto item = parseType(node["items"].as<std::string>());
      if (!item || *item == ParamType::kList || *item == ParamType::kMap) {
        return bad("items must be bool, int, double or string");
      }
      spec.item_type = *item;
    }
  } catch (const YAML::Exception& e) {
    return bad(std::string("malformed schema entry: ") + e.what());
  }
  if (spec.type == ParamType::kList && !node["items"]) return bad("a list needs 'items'");
  if (spec.path && spec.type != ParamType::kString) return bad("'path: true' needs type string");
  // `sets` (param_sets.hpp) is read from the top level of the schema text, where it is checked.
  if (node["sets"] && path.find('.') != std::string::npos) return bad("'sets' only at top level");
  if (node["parameters"]) {
    if (spec.type != ParamType::kMap) return bad("'parameters' is only allowed for type map");
    auto nested = parseParameters(node["parameters"], origin, path);
    if (!nested) return nested.status();
    spec.nested = nested.value();
  }
  if (spec.type == ParamType::kMap && !spec.nested && !spec.open) {
    return bad("a map needs 'parameters' or 'open: true'");
  }
  if (node["default"]) spec.default_value = YAML::Clone(node["default"]);
  if (spec.required && node["default"]) return bad("a required parameter has no default");
  return spec;
}

Expected<std::shared_ptr<const ParamSchema>> parseParameters(const YAML::Node& params,
                                                             const std::string& origin,
                                                             const std::string& path) {
  auto schema = std::make_shared<ParamSchema>();
  if (params.IsNull()) return std::shared_ptr<const ParamSchema>(schema);
  if (!params.IsMap()) {
    return core::invalidArgument(origin + ": " + path + ": 'parameters' must be a map");
  }
  for (const auto& kv : params) {
    const std::string name = kv.first.as<std::string>();
    auto spec = parseSpec(name, kv.second, origin, path.empty() ? name : path + "." + name);
    if (!spec) return spec.status();
    schema->params.push_back(std::move(spec.value()));
  }
  return std::shared_ptr<const ParamSchema>(schema);
}

void checkScalar(const ParamSpec& spec, ParamType type, const YAML::Node& value,
                 const std::string& where, const std::string& path,
                 std::vector<ValidationIssue>& issues) {
  auto add = [&](const std::string& message) { issues.push_back({where, path, message}); };
  if (!value.IsScalar()) {
    add(std::string("expected ") + paramTypeName(type) + ", got " + scalarText(value));
    return;
  }
  std::optional<double> number;
  try {
    switch (type) {
      case ParamType::kBool:
        (void)value.as<bool>();
        break;
      case ParamType::kInt:
        number = static_cast<double>(value.as<long long>());
        break;
      case ParamType::kDouble:
        number = value.as<double>();
        if (!std::isfinite(*number)) {
          add("value " + scalarText(value) + " is not a finite number");
          return;
        }
        break;
      case ParamType::kString:
        break;
      default:
        break;
    }
  } catch (const YAML::Exception&) {
    add(std::string("expected ") + paramTypeName(type) + ", got " + scalarText(value));
    return;
  }
  if (number) {
    if ((spec.min && *number < *spec.min) || (spec.max && *number > *spec.max)) {
      std::ostringstream range;
      range << "[" << (spec.min ? std::to_string(*spec.min) : std::string("-inf")) << ", "
            << (spec.max ? std::to_string(*spec.max) : std::string("inf")) << "]";
      add("value " + value.Scalar() + " is out of range " + range.str());
    }
  }
  if (type == ParamType::kString && !spec.enum_values.empty()) {
    bool known = false;
    std::string list;
    for (const std::string& e : spec.enum_values) {
      known = known || e == value.Scalar();
      list += (list.empty() ? "" : ", ") + e;
    }
    if (!known) add("value '" + value.Scalar() + "' is not one of: " + list);
  }
}

}  // namespace

Expected<std::shared_ptr<const ParamSchema>> ParamSchema::parse(const std::string& yaml_text,
                                                                const std::string& origin) {
  auto doc = loadYamlString(yaml_text, origin);
  if (!doc) return doc.status();
  if (doc->IsNull()) return std::shared_ptr<const ParamSchema>(std::make_shared<ParamSchema>());
  if (!doc->IsMap()) return core::invalidArgument(origin + ": a schema must be a map");
  // A key that is not a scalar (e.g. `? [a, b]`) throws on as<std::string>() here too (found by
  // fuzz_param_schema): inside the try.
  try {
    for (const auto& kv : *doc) {
      if (kv.first.as<std::string>() != "parameters") {
        return core::invalidArgument(origin + ": unknown top-level schema key '" +
                                     kv.first.as<std::string>() + "' (only 'parameters')");
      }
    }
    return parseParameters((*doc)["parameters"], origin, "");
  } catch (const YAML::Exception& e) {
    return core::invalidArgument(origin + ": malformed schema: " + e.what());
  }
}

const ParamSpec* ParamSchema::find(const std::string& name) const {
  for (const ParamSpec& p : params) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

YAML::Node ParamSchema::defaults() const {
  YAML::Node out(YAML::NodeType::Map);
  for (const ParamSpec& p : params) {
    if (p.default_value && !p.default_value.IsNull()) {  // a default Node() is null, not absent
      out[p.name] = YAML::Clone(p.default_value);
    } else if (p.type == ParamType::kMap && p.nested) {
      YAML::Node nested = p.nested->defaults();
      if (nested.size() > 0) out[p.name] = nested;
    }
  }
  return out;
}

std::vector<ValidationIssue> ParamSchema::validate(const YAML::Node& values,
                                                   const std::string& file,
                                                   const std::string& key_path,
                                                   bool check_required) const {
  std::vector<ValidationIssue> issues;
  const auto child_path = [&](const std::string& name) {
    return key_path.empty() ? name : key_path + "." + name;
  };
  if (values && !values.IsNull() && !values.IsMap()) {
    issues.push_back({locationOf(values, file), key_path,
                      "expected a map of parameters, got " + scalarText(values)});
    return issues;
  }
  if (values && values.IsMap()) {
    for (const auto& kv : values) {
      const std::string name = kv.first.as<std::string>();
      const std::string path = child_path(name);
      const std::string where = locationOf(kv.first, file);
      const ParamSpec* spec = find(name);
      if (!spec) {
        std::string message = "unknown key";
        const ParamSpec* closest = nullptr;
        std::size_t best = 3;
        std::string known;
        for (const ParamSpec& p : this->params) {
          known += (known.empty() ? "" : ", ") + p.name;
          const std::size_t d = editDistance(name, p.name);
          if (d < best) best = d, closest = &p;
        }
        if (closest) message += " (did you mean '" + closest->name + "'?)";
        message += "; known keys: " + (known.empty() ? std::string("(none)") : known);
        issues.push_back({where, path, message});
        continue;
      }
      const YAML::Node& value = kv.second;
      const std::string vwhere = locationOf(value, file);
      switch (spec->type) {
        case ParamType::kList:
          if (!value.IsSequence()) {
            issues.push_back({vwhere, path,
                              std::string("expected a list of ") + paramTypeName(spec->item_type) +
                                  ", got " + scalarText(value)});
            break;
          }
          for (std::size_t i = 0; i < value.size(); ++i) {
            checkScalar(*spec, spec->item_type, value[i], locationOf(value[i], file),
                        path + "[" + std::to_string(i) + "]", issues);
          }
          break;
        case ParamType::kMap:
          if (!value.IsMap() && !value.IsNull()) {
            issues.push_back({vwhere, path, "expected a map, got " + scalarText(value)});
          } else if (spec->nested && !spec->open) {
            auto nested = spec->nested->validate(value, file, path, check_required);
            issues.insert(issues.end(), nested.begin(), nested.end());
          }
          break;
        default:
          checkScalar(*spec, spec->type, value, vwhere, path, issues);
          break;
      }
    }
  }
  if (check_required) {
    for (const ParamSpec& p : this->params) {
      if (p.required && !(values && values.IsMap() && values[p.name])) {
        issues.push_back({locationOf(values, file), child_path(p.name),
                          "required parameter is missing (" + p.description + ")"});
      }
    }
  }
  return issues;
}

}  // namespace orfield::config
