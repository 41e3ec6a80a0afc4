// Small helpers for yaml-cpp: safe file loading with file:line:col errors, deep merge for the
// "plugin defaults under the experiment" rule, and the location string of a node.
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>

#include "orfield/core/expected.hpp"
#include "orfield/export.hpp"

namespace orfield::config {

// Parses a YAML file; errors name the file, line and column (1-based), as loadYamlString.
ORFIELD_API core::Expected<YAML::Node> loadYamlFile(const std::filesystem::path& file);
// Parses YAML text; `origin` stands in for the file name in errors. A key repeated in one mapping
// is an error naming both lines (yaml-cpp would keep both and find the first), and so is a key that
// is not a name (a complex `? [a, b]` key, or an empty one): every key of the result is a scalar.
ORFIELD_API core::Expected<YAML::Node> loadYamlString(const std::string& text,
                                                      const std::string& origin);

// "file:line:col" of a node parsed from a file (1-based), or just "file" without a mark.
ORFIELD_API std::string locationOf(const YAML::Node& node, const std::string& file);

// A deep copy of `base` with `overlay` merged over it: maps merge key by key, recursively;
// anything else in the overlay (scalars, sequences) replaces the base value.
ORFIELD_API YAML::Node deepMerge(const YAML::Node& base, const YAML::Node& overlay);

// Levenshtein distance, for "did you mean" hints.
ORFIELD_API std::size_t editDistance(const std::string& a, const std::string& b);

}  // namespace orfield::config
