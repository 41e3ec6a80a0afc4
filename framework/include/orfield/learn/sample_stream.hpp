// SampleStream: training samples, made on background threads while the optimiser runs.
// Simulated towns are recorded once as KITTI-layout sequences (the recorder), a pool of loaded
// frames is kept in memory and refreshed, and each sample is a fresh draw on a pool frame. What a
// frame holds and how a sample is drawn is the task's SampleRecipe (sample_recipe.hpp): the
// learned field's (partial BEV, full free space, blind cells; a route between frontiers, noise,
// augmentation) unless another is given.
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "orfield/core/expected.hpp"
#include "orfield/export.hpp"
#include "orfield/learn/sample_recipe.hpp"
#include "orfield/observe/dataset_format.hpp"
#include "orfield/observe/observer.hpp"
#include "orfield/observe/training_labels.hpp"

namespace orfield::learn {

// One simulated town: a sim config (configs/sim/*.yaml), its seed, optionally another LiDAR.
struct ORFIELD_API TownSpec {
  std::filesystem::path config;
  std::uint64_t seed = 1;
  std::string lidar;  // "" = the config's, else hdl64e | livox_mid360
  int frames = 200;   // recorded frames (10 Hz)

  std::string name() const;  // "<config stem>_s<seed>_<lidar>"
};

struct ORFIELD_API SampleStreamParams {
  std::vector<TownSpec> towns;
  observe::ObserverParams observation;  // grid and free-space settings
  observe::TrainingLabelParams labels;
  int full_scans = 6;         // past and future scans of the full observation (paper: 6)
  int pool_frames = 96;       // frames kept in memory
  double uses_per_frame = 4;  // samples drawn per fresh frame, on average
  int workers = 1;            // background threads
  int queue_capacity = 16;    // samples made ahead
  std::uint64_t seed = 0;

  core::Status validate() const;
};

// Records every town not yet under `cache_dir` (cache_dir/<town name>/sequences/00); returns
// the sequence folders in the order of `towns`. `log(line)` reports each recording.
ORFIELD_API core::Expected<std::vector<std::filesystem::path>> recordTowns(
    const std::vector<TownSpec>& towns, const std::filesystem::path& cache_dir,
    const std::function<void(const std::string&)>& log = {});

struct SampleStreamStats {
  std::uint64_t frames = 0;         // frames loaded into the pool
  std::uint64_t samples = 0;        // samples handed out
  std::uint64_t without_route = 0;  // draws that gave no sample, e.g. no route (redrawn)
};

class ORFIELD_API SampleStream {
 public:
  // Opens the recorded sequences and starts the workers. recipe: null = the learned field's
  // (params.observation, params.labels, params.full_scans).
  static core::Expected<std::unique_ptr<SampleStream>> start(
      const SampleStreamParams& params, const std::vector<std::filesystem::path>& sequences,
      std::shared_ptr<const SampleRecipe> recipe = nullptr);
  ~SampleStream();
  SampleStream(const SampleStream&) = delete;
  SampleStream& operator=(const SampleStream&) = delete;

  // Blocks until a sample is ready; an error when a worker failed (its Status).
  core::Expected<observe::SampleTensors> next();
  SampleStreamStats stats() const;

  // `count` samples made on the calling thread with their own seed: the same for the same
  // sequences, params and seed (the validation set).
  static core::Expected<std::vector<observe::SampleTensors>> fixedSet(
      const SampleStreamParams& params, const std::vector<std::filesystem::path>& sequences,
      int count, std::uint64_t seed, std::shared_ptr<const SampleRecipe> recipe = nullptr);

  struct Impl;

 private:
  explicit SampleStream(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace orfield::learn
