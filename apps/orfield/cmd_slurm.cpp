// `orfield slurm`: a sharded `orfield ablate` or `orfield drive` as a Slurm job array plus a
// dependent merge job (the scripts come from pipeline/tools/slurm_jobs.hpp).
#include <iostream>

#include "command.hpp"
#include "orfield/config/experiment.hpp"
#include "orfield/pipeline/tools/slurm_jobs.hpp"

namespace orfield::cli {
namespace {

struct SlurmArgs {
  pipeline::SlurmJobSpec spec;
  std::string config;
  std::string out;
  bool dry_run = false;
};

// The running orfield binary, so that every task runs the same build as the submitter.
std::filesystem::path selfPath() {
  std::error_code ec;
  auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path() : self;
}

void run(SlurmArgs& args, const GlobalOptions& options) {
  auto fail = [](const core::Status& s) {
    std::cerr << s.message() << "\n";
    throw Exit{1};
  };
  auto& spec = args.spec;
  spec.orfield = selfPath();
  spec.config = args.config;
  spec.out_dir = args.out.empty() ? "runs/slurm_" + spec.config.stem().string() : args.out;
  if (auto s = spec.validate(); !s.isOk()) fail(s);
  // The experiment must load here, before anything is queued.
  auto logger = makeCliLogger(options);
  auto host = makeHost(options, logger);
  if (auto experiment = config::loadExperiment(spec.config, *host); !experiment) {
    fail(experiment.status());
  }
  if (args.dry_run) {
    auto files = pipeline::slurmBatchFiles(spec);
    if (!files) fail(files.status());
    std::cout << "# array.sbatch\n"
              << files->array_script << "\n# merge.sbatch (sbatch --dependency=afterok:<array>)\n"
              << files->merge_script;
    return;
  }
  auto sub = pipeline::submitSlurmJobs(spec);
  if (!sub) fail(sub.status());
  std::cout << "array job: " << sub->array_job_id << " (" << sub->array_file.string() << ")\n"
            << "merge job: " << sub->merge_job_id << " (" << sub->merge_file.string() << ")\n"
            << "merged run: " << (std::filesystem::absolute(spec.out_dir) / "merged").string()
            << "\n";
}

void setup(CLI::App& app, GlobalOptions& options) {
  auto* cmd = app.add_subcommand(
      "slurm",
      "Submit a sharded ablate, drive or dataset build as a Slurm job array and a merge job");
  auto args = std::make_shared<SlurmArgs>();
  cmd->add_option("CONFIG", args->config, "Experiment YAML")->required();
  cmd->add_option("--shards", args->spec.shards, "Number of shards N (array tasks 0..N-1)")
      ->required();
  cmd->add_option(
      "--command", args->spec.command,
      "Sharded subcommand: ablate (default), drive or dataset (dataset build, joined by "
      "dataset merge)");
  cmd->add_option("--out", args->out,
                  "Folder of the shards (shard_I/), the batch files and logs (slurm/) and the "
                  "merged run (merged/); default runs/slurm_<config name>");
  cmd->add_option("--partition", args->spec.partition, "sbatch --partition");
  cmd->add_option("--time", args->spec.time_limit, "sbatch --time per task, e.g. 02:00:00");
  cmd->add_option("--tasks", args->spec.tasks,
                  "Submit only these tasks (e.g. 1 or 0,2-3): resubmits killed shards, which "
                  "resume their folders; the merge waits for them");
  cmd->add_flag("--dry-run", args->dry_run, "Print the batch files; submit nothing");
  cmd->add_option("ARGS", args->spec.extra_args,
                  "After --: arguments for every task, e.g. -- --frames 0:400:5");
  cmd->footer(
      "Examples:\n"
      "  orfield slurm configs/ablation/paper.yaml --shards 16 --time 02:00:00 --out runs/paper\n"
      "  orfield slurm configs/drive/paper.yaml --command drive --shards 8 --partition cpu\n"
      "  orfield slurm kitti00_dataset.yaml --command dataset --shards 4 --out runs/ds\n"
      "  orfield slurm configs/ablation/demo.yaml --shards 4 --dry-run -- --frames 0:300:10\n"
      "  orfield slurm CONFIG --shards 16 --out runs/paper --tasks 3   # resubmit task 3\n"
      "Prints the array's and the merge's job ids; the merge runs only when every task succeeded.");
  cmd->callback([&options, args] { run(*args, options); });
}

}  // namespace
ORFIELD_CLI_COMMAND("slurm", setup);
}  // namespace orfield::cli
