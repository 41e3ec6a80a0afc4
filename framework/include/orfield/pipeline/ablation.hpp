// Ablation runner: every (field, planner) pair of an experiment over every frame of its driver,
// in one process. Each frame's Observation is built once and each field computed once per frame,
// then shared by every planner on it. Rows go to metrics.jsonl and results.csv a frame at a time;
// a run folder that already holds rows resumes after its last complete frame. At the end the
// summaries (summary.md, summary.tex, timing.md) and pictures (viz/) are written from all rows.
#pragma once

#include <spdlog/logger.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "orfield/config/experiment.hpp"
#include "orfield/core/expected.hpp"
#include "orfield/export.hpp"
#include "orfield/plugin/plugin_host.hpp"

namespace orfield::pipeline {

// Frames A:B:STEP of the driver's frame indices (B exclusive, -1 = to the end).
struct ORFIELD_API FrameSelection {
  std::int64_t begin = 0;
  std::int64_t end = -1;
  std::int64_t step = 1;

  bool contains(std::int64_t index) const;
  // "A:B:STEP", "A:B", "A:", ":B", "::5"; errors name the text.
  static core::Expected<FrameSelection> parse(const std::string& text);
};

// Shard I of N (0 <= I < N): the k-th selected frame belongs to shard k mod N.
struct ORFIELD_API Shard {
  int index = 0;
  int count = 1;

  static core::Expected<Shard> parse(const std::string& text);  // "I/N"
};

struct AblationOptions {
  std::filesystem::path out_dir;  // the run folder (created by the caller)
  std::vector<std::string> only;  // keep pairs whose field id, planner id or method name is listed
  FrameSelection frames;
  Shard shard;
  bool progress = true;
  bool summaries = true;  // write summary.md / .tex / timing.md and viz at the end
};

struct AblationSummary {
  std::int64_t frames_evaluated = 0;  // in this invocation
  std::int64_t frames_resumed = 0;    // already in the folder
  std::int64_t rows = 0;              // in the folder at the end
  std::int64_t failed_rows = 0;
  std::int64_t driver_errors = 0;
  int dropped_partial_lines = 0;  // of a killed earlier run
};

// The pairs of `experiment` that `only` keeps (all when empty); unknown names are an error.
ORFIELD_API core::Expected<std::vector<std::pair<std::string, std::string>>> selectPairs(
    const config::Experiment& experiment, const std::vector<std::string>& only);

ORFIELD_API core::Expected<AblationSummary> runAblation(
    const config::Experiment& experiment, plugin::PluginHost& host, const AblationOptions& options,
    const std::shared_ptr<spdlog::logger>& logger);

}  // namespace orfield::pipeline
