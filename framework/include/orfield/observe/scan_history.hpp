// The scan history of the partial observation: how many of the latest frames the Observer keeps
// for `observation.past_scans` (it aggregates the paper's selection of them into each frame). A
// runner that seeks reads these frames in full before every frame it evaluates; every frame
// before them matters only by its pose (route localisation, ground-truth cut).
#pragma once

#include <cstddef>

namespace orfield::observe {

// Frames kept for past_scans = n: 4 n + 4 (none for n = 0).
inline std::size_t scanHistoryFrames(int past_scans) {
  return past_scans > 0 ? 4 * static_cast<std::size_t>(past_scans) + 4 : 0;
}

}  // namespace orfield::observe
