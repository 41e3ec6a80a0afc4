// Slurm jobs for a sharded run (`orfield slurm`, docs/running-at-scale.md): one job array whose
// task I runs `orfield <command> CONFIG --shard I/N --out DIR/shard_I`, and one merge job,
// submitted with an afterok dependency on the array, that runs `orfield merge DIR/shard_0 ...
// --out DIR/merged` (for training data: `orfield dataset build` shards and `orfield dataset
// merge`). The shard count N is written into the array script as a number (not taken
// from SLURM_ARRAY_TASK_COUNT), so tasks resubmitted alone (`tasks`, or `sbatch --array=I
// array.sbatch`) still run shard I of N and resume their own folders. All paths in the scripts
// are absolute.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "orfield/core/expected.hpp"
#include "orfield/export.hpp"

namespace orfield::pipeline {

struct ORFIELD_API SlurmJobSpec {
  std::string command = "ablate";  // ablate | drive | dataset (dataset build + dataset merge)
  std::filesystem::path orfield;   // the orfield binary (made absolute)
  std::filesystem::path config;    // the experiment (made absolute)
  std::filesystem::path out_dir;   // shards in out_dir/shard_I, merged in out_dir/merged
  int shards = 1;                  // N >= 1
  std::string partition;           // sbatch --partition; empty = the cluster's default
  std::string time_limit;          // sbatch --time (e.g. 02:00:00, 1-00:00:00); empty = default
  std::string tasks;               // submit only these array tasks (sbatch --array, e.g. "1,3")
  std::vector<std::string> extra_args;  // appended to every task's command line (e.g. --frames)
  std::string sbatch = "sbatch";        // the program to submit with (looked up on PATH)

  // Names the field and value at fault (command, shards, partition, time, tasks, empty paths).
  core::Status validate() const;
};

struct SlurmBatchFiles {
  std::string array_script;  // the job array, one task per shard
  std::string merge_script;  // `orfield merge` of every shard folder
};

// The two batch scripts of a valid spec (paths made absolute).
ORFIELD_API core::Expected<SlurmBatchFiles> slurmBatchFiles(const SlurmJobSpec& spec);

struct SlurmSubmission {
  std::filesystem::path array_file;  // out_dir/slurm/array.sbatch
  std::filesystem::path merge_file;  // out_dir/slurm/merge.sbatch
  std::string array_job_id;
  std::string merge_job_id;
};

// Writes both scripts into out_dir/slurm/ and submits them with `sbatch --parsable` (the merge
// with --dependency=afterok:<array id>). Errors: sbatch not found, sbatch failing (its exit
// status and stderr), an answer that is no job id; when the merge fails after the array was
// submitted, the message names the array's job id.
ORFIELD_API core::Expected<SlurmSubmission> submitSlurmJobs(const SlurmJobSpec& spec);

// Quotes `text` for a POSIX shell (single quotes; a quote inside becomes '\'').
ORFIELD_API std::string shellQuote(const std::string& text);

}  // namespace orfield::pipeline
