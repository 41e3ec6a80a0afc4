// ConfigKind: which of orfield's YAML files a document is, told from its top-level keys: an
// experiment (driver/fields/planners/ablation: `orfield config validate|run|ablate|drive`), a
// simulator config (town/lidar/ego/...: `orfield simulate`, or `driver: {plugin: sim, config:}`)
// or a training config (network/data/optimiser/run: `orfield train`). Used by `config validate`
// to validate a file as what it is, or to say which command takes it.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

#include "orfield/export.hpp"

namespace orfield::config {

enum class ConfigKind { kExperiment, kSim, kTrain };

// An experiment unless the map has a key only the other kinds have and none of an experiment's
// plugin sections.
ORFIELD_API ConfigKind configKindOf(const YAML::Node& root);

// "experiment", "sim config", "training config".
ORFIELD_API const char* configKindName(ConfigKind kind);

// The command that takes a file of this kind, e.g. "orfield simulate FILE --out DIR".
ORFIELD_API std::string commandFor(ConfigKind kind, const std::string& file);

}  // namespace orfield::config
