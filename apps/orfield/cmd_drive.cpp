// `orfield drive`: the closed-loop online test. Every method of the experiment drives every
// scene of its `drive:` section from each starting position (pipeline/runners/drive.hpp); records,
// Coverage(r) curves, maps and the summary go to the run folder.
#include <iostream>

#include "command.hpp"
#include "orfield/config/experiment.hpp"
#include "orfield/pipeline/records/run_folder.hpp"
#include "orfield/pipeline/runners/drive.hpp"

namespace orfield::cli {
namespace {

struct DriveArgs {
  std::string file, out, shard;
  std::vector<std::string> only, scenes;
  double time_limit_s = -1.0, realtime_factor = -1.0;
  int starts = -1;
  bool no_progress = false;
};

void addOptions(CLI::App* cmd, DriveArgs* args) {
  cmd->add_option("CONFIG", args->file, "Experiment YAML with a drive: section")->required();
  cmd->add_option("--out", args->out,
                  "Run folder (created, or resumed when it holds drives); default: a new "
                  "runs/<time>_<name>/ and runs/latest");
  cmd->add_option("--only", args->only, "Keep these field ids, planner ids or methods")
      ->expected(1, -1);
  cmd->add_option("--scene", args->scenes, "Drive only these scene ids")->expected(1, -1);
  cmd->add_option("--starts", args->starts, "Only the first N starting positions of each scene");
  cmd->add_option("--time-limit", args->time_limit_s,
                  "Simulated seconds per drive (overrides drive.time_limit_s)");
  cmd->add_option("--realtime-factor", args->realtime_factor,
                  "Simulated compute time = measured x factor (0: compute time not counted)");
  cmd->add_option("--shard", args->shard,
                  "Run shard I of N of the drives; join with orfield merge");
  cmd->add_flag("--no-progress", args->no_progress, "No progress line on stderr");
  cmd->footer(
      "Examples:\n"
      "  orfield drive configs/drive/paper.yaml\n"
      "  orfield drive configs/drive/smoke.yaml --out /tmp/drive\n"
      "  orfield drive configs/drive/paper.yaml --only IOr/Bez Mo --scene small --starts 1\n"
      "  orfield drive configs/drive/paper.yaml --realtime-factor 0   # speed not counted\n"
      "Writes drive.csv / drive.jsonl (one row per method x scene x start), summary.md, "
      "coverage_<scene>.png and map_<scene>.png. Run it again with the same --out to resume.");
}

core::Expected<pipeline::DriveOptions> optionsOf(const DriveArgs& args) {
  pipeline::DriveOptions opt;
  opt.only = args.only;
  opt.scenes = args.scenes;
  opt.progress = !args.no_progress;
  if (args.time_limit_s >= 0.0) opt.time_limit_s = args.time_limit_s;
  if (args.realtime_factor >= 0.0) opt.realtime_factor = args.realtime_factor;
  if (args.starts >= 0) {
    if (args.starts < 1) return core::invalidArgument("--starts must be >= 1");
    opt.starts = args.starts;
  }
  if (!args.shard.empty()) {
    auto s = pipeline::Shard::parse(args.shard);
    if (!s) return s.status();
    opt.shard = s.value();
  }
  return opt;
}

void setup(CLI::App& app, GlobalOptions& options) {
  auto* cmd = app.add_subcommand(
      "drive", "Closed-loop online test: every method drives whole simulated towns");
  auto args = std::make_shared<DriveArgs>();
  addOptions(cmd, args.get());
  cmd->callback([&options, args] {
    auto logger = makeCliLogger(options);
    auto host = makeHost(options, logger);
    auto fail = [](const core::Status& s) {
      std::cerr << s.message() << "\n";
      throw Exit{1};
    };
    auto experiment = config::loadExperiment(args->file, *host);
    if (!experiment) fail(experiment.status());
    auto opt = optionsOf(*args);
    if (!opt) fail(opt.status());
    if (args->out.empty()) {
      auto dir = pipeline::createRunFolder("runs", experiment->name);
      if (!dir) fail(dir.status());
      opt->out_dir = dir.value();
    } else {
      opt->out_dir = args->out;
      std::error_code ec;
      std::filesystem::create_directories(opt->out_dir, ec);
      if (ec) fail(core::ioError(args->out + ": cannot create: " + ec.message()));
    }
    auto summary = pipeline::runDrive(*experiment, *host, opt.value(), logger);
    if (!summary) fail(summary.status());
    std::cout << "run folder: " << opt->out_dir.string() << "\n"
              << "drives: " << summary->drives_run << " run, " << summary->drives_resumed
              << " resumed, " << summary->drives_failed << " failed, " << summary->records
              << " in the folder\n"
              << "summary: " << (opt->out_dir / "summary.md").string() << "\n";
    if (summary->records > 0 && summary->drives_failed == summary->records) {
      std::cerr << "every drive failed (see drive.csv's message column)\n";
      throw Exit{1};
    }
  });
}

}  // namespace
ORFIELD_CLI_COMMAND("drive", setup);
}  // namespace orfield::cli
