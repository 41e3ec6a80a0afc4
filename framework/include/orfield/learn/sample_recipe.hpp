// SampleRecipe: what a training task draws its samples from. The SampleStream keeps a pool of
// loaded frames (PoolFrame, immutable, shared) and draws samples from them on worker threads; a
// recipe says how a frame of a recorded KITTI-layout sequence is loaded and how one sample is
// drawn from it. Two recipes: the learned field's (frontier labels on the full free space,
// method reference §3) and the end-to-end baseline's (the observation the planner sees at run
// time, with the driven future as K waypoints, body frame, metres).
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <random>

#include "orfield/core/expected.hpp"
#include "orfield/export.hpp"
#include "orfield/io/kitti_sequence_reader.hpp"
#include "orfield/observe/dataset_format.hpp"
#include "orfield/observe/observer.hpp"
#include "orfield/observe/training_labels.hpp"

namespace orfield::learn {

// What samples of one frame are drawn from; each recipe has its own.
struct ORFIELD_API PoolFrame {
  virtual ~PoolFrame();
};

class ORFIELD_API SampleRecipe {
 public:
  virtual ~SampleRecipe();
  virtual core::Expected<std::shared_ptr<const PoolFrame>> load(const io::KittiSequence& sequence,
                                                                std::size_t index) const = 0;
  // One sample drawn from `frame` (made by load() of this recipe); nullopt when this draw gives
  // none (no route found), so the stream draws again. Deterministic for a given rng state.
  virtual core::Expected<std::optional<observe::SampleTensors>> draw(
      const PoolFrame& frame, std::mt19937_64* rng) const = 0;
};

// The learned field: the partial BEV, the full free space (past and future scans) and the blind
// cells of a frame; each draw is observe::makeTrainingSample (a route between frontiers).
ORFIELD_API std::shared_ptr<const SampleRecipe> fieldRecipe(
    const observe::ObserverParams& observation, const observe::TrainingLabelParams& labels,
    int full_scans);

// The end-to-end baseline. Each draw perturbs the sequence's OSM route (a rigid shift and a
// rotation about the ego), observes the frame as a runner would (observe::Observer, current
// scan, causal localisation from scratch), mirrors it left-right with `mirror_probability`, and
// takes the driven future as waypoints at k * spacing_m of arc length (k = 1..K).
struct ORFIELD_API TrajectorySampleParams {
  int waypoints = 20;
  double spacing_m = 1.25;
  double mirror_probability = 0.5;
  double route_shift_m = 2.0;     // uniform in [-s, s] along each axis
  double route_rotate_deg = 3.0;  // uniform in [-r, r] about the ego
  double min_future_m = 10.0;     // frames whose driven future is shorter give no sample

  core::Status validate() const;
};

ORFIELD_API std::shared_ptr<const SampleRecipe> trajectoryRecipe(
    const observe::ObserverParams& observation, const TrajectorySampleParams& params);

// The K waypoints at arc lengths k * spacing_m (k = 1..K) along `path` from its first point,
// with valid[k] = 0 beyond its end (the last point is repeated there).
ORFIELD_API void waypointsAlong(const core::Path& path, int waypoints, double spacing_m,
                                std::vector<float>* xy, std::vector<float>* valid);

}  // namespace orfield::learn
