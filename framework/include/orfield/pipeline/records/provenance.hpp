// Provenance of a run: which plugin libraries ran (file, type, kind, the framework version they
// were built against, build fingerprint, SHA-256 of the .so) and the git revision of the source
// tree the framework was built from, as recorded in run.json so that a result names its code;
// and the selection (--frames, --only, --shard) the run was invoked with, so that it re-runs.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "orfield/config/experiment.hpp"
#include "orfield/core/expected.hpp"
#include "orfield/export.hpp"
#include "orfield/pipeline/settings/selection.hpp"
#include "orfield/pipeline/stages/plugin_set.hpp"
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

// What an `orfield ablate` invocation selected, as its flags' canonical text ("A:B:STEP" with an
// empty B for open, "I/N"); a folder resumed with other flags records the last invocation's.
struct RunSelection {
  std::string frames = "0::1";
  std::vector<std::string> only;  // empty: every pair
  std::string shard = "0/1";
  friend bool operator==(const RunSelection&, const RunSelection&) = default;
};

struct Provenance {
  std::string source_revision;  // `git rev-parse HEAD` when the build was configured, or "unknown"
  std::string framework_version;
  std::vector<PluginLibraryRecord> plugins;  // sorted by type, one per type
  RunSelection selection;
};

ORFIELD_API RunSelection runSelection(const FrameSelection& frames, const Shard& shard,
                                      const std::vector<std::string>& only);

// The selection of a folder merged from shard folders of these selections: with the same
// frames and `--only`, shards 0..N-1 of one N, each once, are the whole run ("0/1"); a subset is
// recorded as "I,J/N" and `missing` (when given) gets a line naming the shards left out. Differing
// frames, `--only` or shard counts keep the first selection and say so in `missing`.
ORFIELD_API RunSelection mergeSelections(const std::vector<RunSelection>& shards,
                                         std::string* missing = nullptr);

// The selection as `orfield ablate` flags, e.g. "--frames 0:6:1 --shard 0/1 --only Gr Ne/RRT".
ORFIELD_API std::string selectionFlags(const RunSelection& selection);

// The selection recorded in the run.json beside `config_file` (a run folder's config.yaml);
// nullopt when there is none or it records no selection (an older folder).
ORFIELD_API std::optional<RunSelection> recordedSelection(const std::filesystem::path& config_file);

// The git revision of the source tree recorded at configure time ("unknown" outside a checkout).
ORFIELD_API std::string sourceRevision();

// SHA-256 of a file's bytes as 64 lower-case hex digits.
ORFIELD_API core::Expected<std::string> sha256OfFile(const std::filesystem::path& file);

// The libraries of the experiment's driver and of every field source and planner `plugins`
// created, with the source revision.
ORFIELD_API Provenance runProvenance(const config::Experiment& experiment,
                                     const plugin::PluginHost& host, const PluginSet& plugins);

}  // namespace orfield::pipeline
