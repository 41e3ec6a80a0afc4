// Ablation runner: every (field, planner) pair of an experiment over every frame of its driver,
// in one process. Each frame's Observation is built once and each field computed once per frame,
// then shared by every planner on it. Rows go to metrics.jsonl and results.csv a frame at a time;
// a run folder that already holds rows resumes after its last complete frame (refused when the
// config changed: config_hash.hpp). A frame the driver cannot read costs only its own rows
// (status read_failed); the run goes on and the summary counts them. At the end the
// summaries (summary.md, summary.tex, timing.md) and pictures (viz/) are written from all rows.
// The runner composes the pipeline's stages (docs/architecture.md section 1): RunSetup (plugins,
// settings, pairs), the Observer (with the DTW pre-pass when asked), FrameStream, the frame
// stages (computeFields), the method step (runMethod), row evaluation, ResultSink (lock, resume,
// append) and RunViz.
#pragma once

#include <spdlog/logger.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "orfield/config/experiment.hpp"
#include "orfield/core/expected.hpp"
#include "orfield/export.hpp"
#include "orfield/pipeline/settings/selection.hpp"
#include "orfield/plugin/plugin_host.hpp"

namespace orfield::pipeline {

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
  std::int64_t failed_rows = 0;       // in the folder at the end, read_failed included
  std::int64_t read_failed_rows = 0;  // in the folder at the end: frames the driver could not read
  std::int64_t non_finite_rows = 0;   // not failed, with a NaN or inf metric (kept, counted)
  std::int64_t driver_errors = 0;     // failed driver calls of this invocation (both kinds)
  std::int64_t frames_read_failed = 0;  // frames the driver named and skipped in this invocation
  // Driver reads of whole frames in this invocation: with a driver that seeks, this shard's
  // frames and the scan history before each; else every frame streamed (FrameStream::planReads).
  std::int64_t frames_read_whole = 0;
  int dropped_partial_lines = 0;  // of a killed earlier run
  int unreadable_lines = 0;       // of metrics.jsonl at the end (0 unless damaged)
  // Per sequence whose route lies far from its trajectory or runs against it (observe/
  // route_fit.hpp): the warning, also logged and noted in run.json.
  std::vector<std::string> route_warnings;
};

ORFIELD_API core::Expected<AblationSummary> runAblation(
    const config::Experiment& experiment, plugin::PluginHost& host, const AblationOptions& options,
    const std::shared_ptr<spdlog::logger>& logger);

}  // namespace orfield::pipeline
