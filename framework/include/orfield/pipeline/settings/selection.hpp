// Selection: which frames and which methods a run evaluates. Frames are A:B:STEP of the
// driver's frame indices, optionally one shard I of N of them (the k-th selected frame belongs to
// shard k mod N); methods are the experiment's (field, planner) pairs that `--only` keeps.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "orfield/config/experiment.hpp"
#include "orfield/core/expected.hpp"
#include "orfield/export.hpp"

namespace orfield::pipeline {

using Pairs = std::vector<std::pair<std::string, std::string>>;  // (field id, planner id)

// Frames A:B:STEP of the driver's frame indices (B exclusive, -1 = to the end).
struct ORFIELD_API FrameSelection {
  std::int64_t begin = 0;
  std::int64_t end = -1;
  std::int64_t step = 1;

  bool contains(std::int64_t index) const;
  // "A:B:STEP", "A:B", "A:", ":B", "::5" (B exclusive, an omitted end is open), or "N" for the
  // first N frames (0:N): what --frames means in every subcommand. Errors name the text.
  static core::Expected<FrameSelection> parse(const std::string& text);
};

// Shard I of N (0 <= I < N): the k-th selected frame belongs to shard k mod N.
struct ORFIELD_API Shard {
  int index = 0;
  int count = 1;

  static core::Expected<Shard> parse(const std::string& text);  // "I/N"
  // Whether the k-th unit of a run (frame, drive) in its fixed order is this shard's: the one
  // definition of "which units are mine" (ShardedFrames, orfield drive).
  bool owns(std::int64_t k) const { return k % count == index; }
};

// The frames of one shard of a selection, decided as the driver streams them in order.
class ORFIELD_API ShardedFrames {
 public:
  ShardedFrames(FrameSelection frames, Shard shard) : frames_(frames), shard_(shard) {}
  // Whether the frame with this index is this shard's (call once per streamed frame, in order).
  bool take(std::int64_t index);
  // How many frames of a sequence of `total` frames this shard evaluates (-1 when unknown).
  std::int64_t expectedCount(std::int64_t total) const;

 private:
  FrameSelection frames_;
  Shard shard_;
  std::int64_t selected_ = 0;
};

// The pairs of `experiment` that `only` keeps (all when empty); unknown names are an error.
ORFIELD_API core::Expected<Pairs> selectPairs(const config::Experiment& experiment,
                                              const std::vector<std::string>& only);

}  // namespace orfield::pipeline
