// `orfield ablate`: every (field, planner) pair of an experiment over every frame of its driver,
// in one process, into a run folder (results.csv, metrics.jsonl, summaries, viz/).
#include <iostream>

#include "command.hpp"
#include "orfield/config/experiment.hpp"
#include "orfield/pipeline/records/run_folder.hpp"
#include "orfield/pipeline/runners/ablation.hpp"

namespace orfield::cli {
namespace {

struct AblateArgs {
  std::string file;
  std::string out;
  std::vector<std::string> only;
  std::string frames;
  std::string shard;
  bool no_progress = false;
};

void setup(CLI::App& app, GlobalOptions& options) {
  auto* cmd = app.add_subcommand(
      "ablate", "Run every field x planner pair of an experiment over every frame");
  auto args = std::make_shared<AblateArgs>();
  cmd->add_option("CONFIG", args->file, "Experiment YAML")->required();
  cmd->add_option("--out", args->out,
                  "Run folder (created, or resumed when it holds rows); default: a new "
                  "runs/<time>_<name>/ and runs/latest");
  cmd->add_option("--only", args->only, "Keep the pairs of these field ids, planner ids or methods")
      ->expected(1, -1);
  cmd->add_option("--frames", args->frames,
                  "Frames A:B:STEP (B exclusive, an end left out is open) or N (the first N), "
                  "e.g. 0:400:10");
  cmd->add_option("--shard", args->shard, "Run shard I of N (0 <= I < N); join with orfield merge");
  cmd->add_flag("--no-progress", args->no_progress, "No progress line on stderr");
  cmd->footer(
      "Examples:\n"
      "  orfield ablate configs/ablation/demo.yaml\n"
      "  orfield ablate configs/ablation/paper.yaml --out runs/paper --frames 0:400:5\n"
      "  orfield ablate configs/ablation/paper.yaml --only Gr Ne/RRT --out runs/gr\n"
      "  orfield ablate CONFIG --out runs/s0 --shard 0/4   # then: orfield merge runs/s* --out "
      "runs/all\n"
      "Run it again with the same --out to resume a killed run (no lost or duplicated rows).");
  cmd->callback([&options, args] {
    auto logger = makeCliLogger(options);
    auto host = makeHost(options, logger);
    auto experiment = config::loadExperiment(args->file, *host);
    auto fail = [](const core::Status& s) {
      std::cerr << s.message() << "\n";
      throw Exit{1};
    };
    if (!experiment) fail(experiment.status());
    pipeline::AblationOptions opt;
    opt.only = args->only;
    opt.progress = !args->no_progress;
    if (!args->frames.empty()) {
      auto f = pipeline::FrameSelection::parse(args->frames);
      if (!f) fail(f.status());
      opt.frames = f.value();
    }
    if (!args->shard.empty()) {
      auto s = pipeline::Shard::parse(args->shard);
      if (!s) fail(s.status());
      opt.shard = s.value();
    }
    // Check the pair selection before a run folder is created.
    if (auto pairs = pipeline::selectPairs(*experiment, opt.only); !pairs) fail(pairs.status());
    std::filesystem::path previous_latest;
    bool new_folder = false;
    if (args->out.empty()) {
      previous_latest = pipeline::latestRunTarget("runs");
      auto dir = pipeline::createRunFolder("runs", experiment->name);
      if (!dir) fail(dir.status());
      opt.out_dir = dir.value();
      new_folder = true;
    } else {
      opt.out_dir = args->out;
      std::error_code ec;
      std::filesystem::create_directories(opt.out_dir, ec);
      if (ec) fail(core::ioError(opt.out_dir.string() + ": cannot create: " + ec.message()));
    }
    // A run that produced nothing leaves no folder behind and runs/latest where it was.
    auto failRun = [&](const core::Status& s) {
      if (new_folder) (void)pipeline::discardRunFolder("runs", opt.out_dir, previous_latest);
      fail(s);
    };
    auto summary = pipeline::runAblation(*experiment, *host, opt, logger);
    if (!summary) failRun(summary.status());
    if (summary->rows == 0) {
      failRun(core::failedPrecondition(
          "no frame was evaluated: --frames " + (args->frames.empty() ? "(all)" : args->frames) +
          (opt.shard.count > 1 ? " --shard " + args->shard : "") +
          " selects none of the driver's frames, or the driver delivered none"));
    }
    std::cout << "run folder: " << opt.out_dir.string() << "\n"
              << "frames evaluated: " << summary->frames_evaluated
              << " (resumed: " << summary->frames_resumed << "), rows: " << summary->rows
              << ", failed rows: " << summary->failed_rows
              << ", driver errors: " << summary->driver_errors << "\n";
    if (summary->read_failed_rows + summary->non_finite_rows + summary->unreadable_lines > 0) {
      std::cout << "rows read_failed (frame not readable): " << summary->read_failed_rows
                << ", rows with a NaN/inf metric: " << summary->non_finite_rows
                << ", unreadable lines dropped: " << summary->unreadable_lines << "\n";
    }
    std::cout << "summary: " << (opt.out_dir / "summary.md").string() << "\n";
    if (summary->failed_rows == summary->rows) {
      std::cerr << "every row failed: no method produced a plan (see the failed-rows table of "
                << (opt.out_dir / "summary.md").string() << ")\n";
      throw Exit{1};
    }
  });
}

}  // namespace
ORFIELD_CLI_COMMAND("ablate", setup);
}  // namespace orfield::cli
