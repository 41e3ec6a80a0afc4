#include "orfield/learn/sample_stream.hpp"

#include <condition_variable>
#include <deque>
#include <mutex>
#include <random>
#include <thread>

#include "orfield/io/atomic_file.hpp"
#include "orfield/io/kitti_sequence_reader.hpp"
#include "orfield/sim/recorder.hpp"
#include "orfield/sim/sim_config.hpp"

namespace orfield::learn {

using FramePtr = std::shared_ptr<const PoolFrame>;

std::string TownSpec::name() const {
  return config.stem().string() + "_s" + std::to_string(seed) + (lidar.empty() ? "" : "_" + lidar);
}

core::Status SampleStreamParams::validate() const {
  if (towns.empty()) return core::invalidArgument("towns: at least one training town is required");
  if (full_scans < 1 || full_scans > 20)
    return core::invalidArgument("full_scans = " + std::to_string(full_scans) +
                                 " must be in [1, 20]");
  if (pool_frames < 1 || pool_frames > 4096)
    return core::invalidArgument("pool_frames = " + std::to_string(pool_frames) +
                                 " must be in [1, 4096]");
  if (!(uses_per_frame >= 1.0 && uses_per_frame <= 1000.0))
    return core::invalidArgument("uses_per_frame = " + std::to_string(uses_per_frame) +
                                 " must be in [1, 1000]");
  if (workers < 1 || workers > 16)
    return core::invalidArgument("workers = " + std::to_string(workers) + " must be in [1, 16]");
  if (queue_capacity < 1 || queue_capacity > 1024)
    return core::invalidArgument("queue_capacity = " + std::to_string(queue_capacity) +
                                 " must be in [1, 1024]");
  return labels.validate();
}

core::Expected<std::vector<std::filesystem::path>> recordTowns(
    const std::vector<TownSpec>& towns, const std::filesystem::path& cache_dir,
    const std::function<void(const std::string&)>& log) {
  std::vector<std::filesystem::path> out;
  for (const TownSpec& t : towns) {
    auto cfg = sim::loadSimConfig(t.config);
    if (!cfg) return cfg.status();
    cfg->seed = t.seed;
    cfg->frames = t.frames;
    if (!t.lidar.empty()) cfg->lidar.model = t.lidar;
    const std::filesystem::path dir = cache_dir / t.name();
    const std::filesystem::path seq = dir / "sequences" / cfg->sequence;
    out.push_back(seq);
    if (std::filesystem::exists(dir / "recorded")) continue;  // written last: complete
    if (log) log("recording town " + t.name() + " (" + std::to_string(t.frames) + " frames)");
    auto summary = sim::recordSequence(*cfg, dir);
    if (!summary) return summary.status().withContext("town " + t.name());
    ORFIELD_RETURN_IF_ERROR(
        io::writeFileAtomic(dir / "recorded", std::to_string(summary->frames) + " frames\n"));
  }
  return out;
}

namespace {

struct OpenSequence {
  io::KittiSequence sequence;
  std::size_t frames = 0;
};

core::Expected<std::vector<OpenSequence>> openSequences(
    const std::vector<std::filesystem::path>& dirs) {
  std::vector<OpenSequence> out;
  for (const auto& d : dirs) {
    auto s = io::KittiSequence::open(d);
    if (!s) return s.status();
    if (!s->hasScans()) return core::failedPrecondition(d.string() + " has no scans");
    const std::size_t n = s->scanCount();
    out.push_back({std::move(*s), n});
  }
  if (out.empty()) return core::invalidArgument("no training sequences");
  return out;
}

core::Expected<FramePtr> loadFrame(const std::vector<OpenSequence>& seqs,
                                   const SampleRecipe& recipe, std::mt19937_64* rng) {
  std::uniform_int_distribution<std::size_t> pick_seq(0, seqs.size() - 1);
  const OpenSequence& s = seqs[pick_seq(*rng)];
  std::uniform_int_distribution<std::size_t> pick_frame(0, s.frames - 1);
  return recipe.load(s.sequence, pick_frame(*rng));
}

std::shared_ptr<const SampleRecipe> recipeOr(std::shared_ptr<const SampleRecipe> recipe,
                                             const SampleStreamParams& p) {
  return recipe ? recipe : fieldRecipe(p.observation, p.labels, p.full_scans);
}

}  // namespace

struct SampleStream::Impl {
  SampleStreamParams params;
  std::shared_ptr<const SampleRecipe> recipe;
  std::vector<OpenSequence> sequences;
  std::vector<std::thread> workers;
  mutable std::mutex mutex;
  std::condition_variable ready, space;
  std::deque<observe::SampleTensors> queue;
  std::vector<FramePtr> pool;
  core::Status error;
  bool stop = false;
  SampleStreamStats stats;

  // Adds a fresh frame when the pool is not full or by chance 1 / uses_per_frame, then draws
  // one pool frame (under the lock; the frame itself is immutable and shared).
  core::Expected<FramePtr> drawFrame(std::mt19937_64* rng) {
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    bool fresh;
    {
      std::lock_guard lock(mutex);
      fresh = static_cast<int>(pool.size()) < params.pool_frames ||
              u01(*rng) < 1.0 / params.uses_per_frame;
    }
    if (fresh) {
      auto f = loadFrame(sequences, *recipe, rng);
      if (!f) return f.status();
      std::lock_guard lock(mutex);
      ++stats.frames;
      if (static_cast<int>(pool.size()) < params.pool_frames) {
        pool.push_back(*f);
      } else {
        pool[std::uniform_int_distribution<std::size_t>(0, pool.size() - 1)(*rng)] = *f;
      }
    }
    std::lock_guard lock(mutex);
    return pool[std::uniform_int_distribution<std::size_t>(0, pool.size() - 1)(*rng)];
  }

  void work(std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    while (true) {
      {
        std::unique_lock lock(mutex);
        space.wait(lock,
                   [&] { return stop || static_cast<int>(queue.size()) < params.queue_capacity; });
        if (stop) return;
      }
      auto frame = drawFrame(&rng);
      core::Expected<std::optional<observe::SampleTensors>> sample =
          frame ? recipe->draw(**frame, &rng)
                : core::Expected<std::optional<observe::SampleTensors>>(frame.status());
      std::lock_guard lock(mutex);
      if (!sample) {
        error = sample.status();
        stop = true;
        ready.notify_all();
        return;
      }
      if (!sample->has_value()) {
        ++stats.without_route;
        continue;
      }
      queue.push_back(std::move(**sample));
      ready.notify_one();
    }
  }
};

SampleStream::SampleStream(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

SampleStream::~SampleStream() {
  {
    std::lock_guard lock(impl_->mutex);
    impl_->stop = true;
  }
  impl_->space.notify_all();
  for (auto& w : impl_->workers) w.join();
}

core::Expected<std::unique_ptr<SampleStream>> SampleStream::start(
    const SampleStreamParams& params, const std::vector<std::filesystem::path>& sequences,
    std::shared_ptr<const SampleRecipe> recipe) {
  ORFIELD_RETURN_IF_ERROR(params.validate());
  auto seqs = openSequences(sequences);
  if (!seqs) return seqs.status();
  auto impl = std::make_unique<Impl>();
  impl->params = params;
  impl->recipe = recipeOr(std::move(recipe), params);
  impl->sequences = std::move(*seqs);
  std::unique_ptr<SampleStream> stream(new SampleStream(std::move(impl)));
  Impl* raw = stream->impl_.get();
  for (int w = 0; w < params.workers; ++w) {
    raw->workers.emplace_back(
        [raw, seed = params.seed * 1000003u + static_cast<unsigned>(w)] { raw->work(seed); });
  }
  return stream;
}

core::Expected<observe::SampleTensors> SampleStream::next() {
  std::unique_lock lock(impl_->mutex);
  impl_->ready.wait(lock, [&] { return !impl_->queue.empty() || !impl_->error.isOk(); });
  if (!impl_->error.isOk()) return impl_->error.withContext("training data");
  observe::SampleTensors s = std::move(impl_->queue.front());
  impl_->queue.pop_front();
  ++impl_->stats.samples;
  impl_->space.notify_one();
  return s;
}

SampleStreamStats SampleStream::stats() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->stats;
}

core::Expected<std::vector<observe::SampleTensors>> SampleStream::fixedSet(
    const SampleStreamParams& params, const std::vector<std::filesystem::path>& sequences,
    int count, std::uint64_t seed, std::shared_ptr<const SampleRecipe> recipe) {
  ORFIELD_RETURN_IF_ERROR(params.validate());
  auto seqs = openSequences(sequences);
  if (!seqs) return seqs.status();
  recipe = recipeOr(std::move(recipe), params);
  std::mt19937_64 rng(seed);
  std::vector<observe::SampleTensors> out;
  int attempts = 0;
  while (static_cast<int>(out.size()) < count) {
    if (++attempts > 20 * count + 20) {
      return core::failedPrecondition("only " + std::to_string(out.size()) + " of " +
                                      std::to_string(count) +
                                      " samples with a route found in the validation town");
    }
    auto frame = loadFrame(*seqs, *recipe, &rng);
    if (!frame) return frame.status();
    auto sample = recipe->draw(**frame, &rng);
    if (!sample) return sample.status();
    if (sample->has_value()) out.push_back(std::move(**sample));
  }
  return out;
}

}  // namespace orfield::learn
