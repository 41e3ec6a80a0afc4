// Trainer: `orfield train`. Trains a DeepOrField network, or the end-to-end baseline when the
// network is a trajectory_cnn, on samples from simulated towns (SampleStream with the task's
// recipe, made on worker threads while the optimiser runs): AdamW, the poly learning-rate
// schedule and gradient clipping of the method reference §4.5, the wrapped L1 loss of §4.4 (the
// waypoint L1 loss for trajectories). One loop, one run folder layout for both. A run
// folder holds config.yaml, train.jsonl, loss.png, checkpoint.pt (every N iterations and on a
// stop request), best.pt (run.keep_best) and, at the end, model.pt with its card model.json.
#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "orfield/core/expected.hpp"
#include "orfield/core/grid.hpp"
#include "orfield/export.hpp"
#include "orfield/learn/model_card.hpp"
#include "orfield/learn/network_spec.hpp"
#include "orfield/learn/sample_stream.hpp"

namespace orfield::learn {

struct ORFIELD_API TrainConfig {
  std::string name = "deeporfield";
  NetworkSpec network;
  SampleStreamParams data;            // towns, observation grid, labels, pool, workers
  TrajectorySampleParams trajectory;  // trajectory_cnn only (waypoints come from `network`)
  TownSpec validation;                // never one of the training towns
  int validation_samples = 24;
  std::uint64_t validation_seed = 12345;
  long iterations = 6000;
  int batch_size = 8;
  double lr = 1e-3;       // backbone (paper: 1e-4 x backbone multiplier 10)
  double head_lr = 1e-4;  // the 1x1 head
  double weight_decay = 1e-4;
  double poly_power = 0.9;  // lr (1 - it / iterations)^power
  double grad_clip = 1.0;   // full-model L2 norm
  // The training loss weighs the cells within ego_radius_m of the ego ego_weight times as much
  // as the rest (the planners' circle; 1 / 0: every cell alike, the paper). The validation loss
  // stays unweighted, so it compares across configs.
  double ego_weight = 1.0;
  double ego_radius_m = 0.0;
  // Warm start: the weights of a model.pt of the same network (a fresh optimiser and schedule);
  // "" = random initialisation. Ignored on --resume (the checkpoint holds the weights).
  std::filesystem::path init_from;
  int threads = 1;  // LibTorch intra-op threads (the workers take the other cores)
  int log_every = 20;
  int validate_every = 200;
  int checkpoint_every = 100;
  // The model is the weights of the lowest validation loss (kept as best.pt while training,
  // early stopping by the validation town) instead of the last iteration's.
  bool keep_best = false;
  std::uint64_t seed = 0;
  std::filesystem::path town_cache;  // recorded towns; "" = <out>/towns
  YAML::Node source;                 // the file as read (written back as config.yaml)

  core::Status validate() const;
  // Sections: name, seed, network, data (towns, validation, validation_samples, pool_frames,
  // uses_per_frame, workers, full_scans, town_cache), observation, labels, trajectory
  // (mirror_probability, route_shift_m, route_rotate_deg, min_future_m), optimiser
  // (iterations, batch_size, lr, head_lr, weight_decay, poly_power, grad_clip, init_from,
  // ego_weight, ego_radius_m), run
  // (threads, log_every, validate_every, checkpoint_every, keep_best). Paths resolve against the
  // file's folder.
  static core::Expected<TrainConfig> fromFile(const std::filesystem::path& file);
};

struct TrainProgress {
  long iteration = 0, iterations = 0;
  double loss = 0.0;     // mean of the last log window [half-turns]
  double val_loss = -1;  // last validation, -1 = none yet
  double samples_per_s = 0.0;
  double eta_s = 0.0;
  double data_wait_share = 0.0;  // share of the window spent waiting for samples
  std::string message;           // a line to log (town recorded, checkpoint, resume), or ""
};

struct TrainSummary {
  long iteration = 0;           // reached
  bool finished = false;        // false: stopped on request, resume with --resume
  std::filesystem::path model;  // model.pt when finished
  ModelCard card;
};

// Trains into `out` (created). resume: goes on from out/checkpoint.pt (same config required).
// `stop` (may be null) is polled every iteration: set it to checkpoint and return early.
ORFIELD_API core::Expected<TrainSummary> train(
    const TrainConfig& config, const std::filesystem::path& out, bool resume,
    const std::string& command_line, const std::function<void(const TrainProgress&)>& progress,
    const std::atomic<bool>* stop = nullptr);

// The training step of train() repeated `steps` times on fixed samples (the same batch every
// step): the loss before each step. For tests and for checking that a network can fit at all.
ORFIELD_API std::vector<double> overfit(const NetworkSpec& spec,
                                        const std::vector<observe::SampleTensors>& samples,
                                        int steps, double lr, std::uint64_t seed);

// The per-cell weights of the training loss (TrainConfig::ego_weight, ego_radius_m), row-major
// on `geometry`: ego_weight within ego_radius_m of the ego (the body-frame origin), 1 elsewhere.
ORFIELD_API std::vector<float> egoLossWeights(const core::GridGeometry& geometry, double ego_weight,
                                              double ego_radius_m);

// Iterations per second of the optimiser alone on random tensors shaped like a batch (for the
// benchmarks): returns samples per second.
ORFIELD_API double measureTrainingThroughput(const NetworkSpec& spec, int rows, int cols,
                                             int batch_size, int steps, int threads);

}  // namespace orfield::learn
