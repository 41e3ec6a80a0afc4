// FieldSet: the field sources of a `fields:` map (id -> {plugin: type, parameters}), created
// through the plugin host with their defaults merged and validated against their schemas.
// Wrappers (masked) find the sources they wrap by id, in any order.
#pragma once

#include <yaml-cpp/yaml.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "orfield/core/expected.hpp"
#include "orfield/export.hpp"
#include "orfield/plugin/plugin_host.hpp"

namespace orfield::observe {

struct FieldSet {
  std::vector<std::pair<std::string, std::shared_ptr<plugin::FieldSource>>> sources;  // map order
};

// `file` names the YAML file in errors ("file: fields.Gr.observation: ...").
ORFIELD_API core::Expected<FieldSet> createFieldSet(const YAML::Node& fields,
                                                    plugin::PluginHost& host,
                                                    const std::string& file);

// The default field set of `orfield render`, with the paper names: the classic sources Ne, IOr,
// Di, Di_full, Gr, Gr_full, FS_IOr and the learned DOr, FS_DOr (the shipped model).
ORFIELD_API YAML::Node defaultFieldsYaml();

}  // namespace orfield::observe
