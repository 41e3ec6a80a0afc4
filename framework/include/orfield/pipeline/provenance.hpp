// Provenance of a run: which plugin libraries ran (file, type, kind, the framework version they
// were built against, build fingerprint, SHA-256 of the .so) and the git revision of the source
// tree the framework was built from, as recorded in run.json so that a result names its code.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "orfield/config/experiment.hpp"
#include "orfield/core/expected.hpp"
#include "orfield/export.hpp"
#include "orfield/pipeline/plugin_set.hpp"
#include "orfield/plugin/plugin_host.hpp"

namespace orfield::pipeline {

struct PluginLibraryRecord {
  std::string type;         // e.g. "field_rrt_star"
  std::string kind;         // field_source | planner | driver
  std::string library;      // absolute path of the .so that provided the type
  std::string version;      // the framework version the plugin was built against
  std::string fingerprint;  // the build fingerprint from its manifest
  std::string sha256;       // of the library file, lower-case hex ("unreadable: ..." if not)
};

struct Provenance {
  std::string source_revision;  // `git rev-parse HEAD` when the build was configured, or "unknown"
  std::string framework_version;
  std::vector<PluginLibraryRecord> plugins;  // sorted by type, one per type
};

// The git revision of the source tree recorded at configure time ("unknown" outside a checkout).
ORFIELD_API std::string sourceRevision();

// SHA-256 of a file's bytes as 64 lower-case hex digits.
ORFIELD_API core::Expected<std::string> sha256OfFile(const std::filesystem::path& file);

// The libraries of the experiment's driver and of every field source and planner `plugins`
// created, with the source revision.
ORFIELD_API Provenance runProvenance(const config::Experiment& experiment,
                                     const plugin::PluginHost& host, const PluginSet& plugins);

}  // namespace orfield::pipeline
