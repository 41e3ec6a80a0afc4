// Reading optional typed keys of a YAML map with errors that name the key: the two steps every
// section parser repeats (is every key known? read each present key as its type).
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "orfield/core/status.hpp"

namespace orfield::config {

// node[key] into *out when present; a wrong type is "<name> = '<value>' has the wrong type",
// where `name` is the key as the user writes it (e.g. "optimiser.lr").
template <class T>
core::Status readOptional(const YAML::Node& node, const std::string& key, const std::string& name,
                          T* out) {
  const YAML::Node v = node[key];
  if (!v) return core::Status::ok();
  try {
    *out = v.as<T>();
  } catch (const YAML::Exception&) {
    return core::invalidArgument(name + " = '" + YAML::Dump(v) + "' has the wrong type");
  }
  return core::Status::ok();
}

// Every key of the map `node` (absent = ok) is one of `known`; else "<section>.<key> is not a
// known key (<known>)".
inline core::Status checkKnownKeys(const YAML::Node& node, const std::string& section,
                                   const std::vector<std::string>& known) {
  if (!node) return core::Status::ok();
  if (!node.IsMap()) return core::invalidArgument(section + " must be a map");
  for (const auto& kv : node) {
    const std::string k = kv.first.as<std::string>();
    bool found = false;
    for (const auto& s : known) found = found || s == k;
    if (found) continue;
    std::string list;
    for (const auto& s : known) list += (list.empty() ? "" : ", ") + s;
    return core::invalidArgument((section.empty() ? "" : section + ".") + k +
                                 " is not a known key (" + list + ")");
  }
  return core::Status::ok();
}

}  // namespace orfield::config
