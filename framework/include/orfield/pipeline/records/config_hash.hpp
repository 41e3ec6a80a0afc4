// Config hashes: what an ablation row depends on, per pair, as short hex hashes (64-bit FNV-1a
// of a canonical text: map keys sorted, numbers normalised, so reordering keys or writing 0.50 for
// 0.5 changes nothing). run.json stores them; resuming a run folder, or merging shards, with a
// different hash for any pair is refused naming the pair and the part that changed.
// The parts: the field's definition (plugin type and effective parameters, with those of the
// instances it names, e.g. a masked field's source), the planner's the same way, the
// `observation:` settings, the `evaluation:` settings that change rows (viz_every, viz_max_frames
// and fusion only draw and are left out) and the seed. Not covered: the driver (the rows are
// keyed by sequence and frame) and the content of files a parameter names (a model, a map).
#pragma once

#include <string>
#include <vector>

#include "orfield/config/experiment.hpp"
#include "orfield/core/status.hpp"
#include "orfield/export.hpp"
#include "orfield/pipeline/settings/selection.hpp"

namespace orfield::pipeline {

struct PairConfigHash {
  std::string field, planner, observation, evaluation, seed;  // 16 hex digits each
  friend bool operator==(const PairConfigHash&, const PairConfigHash&) = default;
};

// The canonical text of a YAML node (the hashed form).
ORFIELD_API std::string canonicalYaml(const YAML::Node& node);

// One entry per pair, in pair order.
ORFIELD_API std::vector<PairConfigHash> pairConfigHashes(const config::Experiment& experiment,
                                                         const Pairs& pairs);

// OK when `before` and `now` agree for every pair; otherwise a kFailedPrecondition naming the
// first pair that differs and which of its parts changed. `before` is what `origin` (a file)
// holds; `fix` ends the message.
ORFIELD_API core::Status checkSameConfig(const std::vector<PairConfigHash>& before,
                                         const std::vector<PairConfigHash>& now, const Pairs& pairs,
                                         const std::string& origin, const std::string& fix);

}  // namespace orfield::pipeline
