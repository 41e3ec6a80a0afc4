// `orfield robustness`: the paper's robustness analysis. At one frame the OSM route is rotated
// about the ego through 360 deg; every method of the ablation plans on each rotation, and the
// share of its planned points inside free space is reported (robustness.csv / .md / .png).
#include <cstdio>
#include <iostream>

#include "command.hpp"
#include "orfield/config/experiment.hpp"
#include "orfield/pipeline/records/run_folder.hpp"
#include "orfield/pipeline/runners/ablation.hpp"
#include "orfield/pipeline/runners/robustness.hpp"

namespace orfield::cli {
namespace {

struct RobustnessArgs {
  std::string file;
  std::string out;
  std::int64_t frame = -1;
  double step_deg = 6.0;
  std::vector<std::string> only;
};

void setup(CLI::App& app, GlobalOptions& options) {
  auto* cmd = app.add_subcommand(
      "robustness",
      "Rotate the OSM route about the ego and measure each method's paths in free space");
  auto args = std::make_shared<RobustnessArgs>();
  cmd->add_option("CONFIG", args->file, "Experiment YAML (needs observation.free_space)")
      ->required();
  cmd->add_option("--frame", args->frame, "Frame index of the driver's sequence")->required();
  cmd->add_option("--out", args->out,
                  "Output folder; default: a new runs/<time>_<name>_robustness/ and runs/latest");
  cmd->add_option("--step-deg", args->step_deg, "Rotation step in degrees, in (0, 180]")
      ->capture_default_str();
  cmd->add_option("--only", args->only, "Keep the pairs of these field ids, planner ids or methods")
      ->expected(1, -1);
  cmd->footer(
      "Examples:\n"
      "  orfield robustness configs/ablation/demo.yaml --frame 20\n"
      "  orfield robustness configs/ablation/demo.yaml --frame 20 --out /tmp/robust --step-deg 10\n"
      "  orfield robustness configs/ablation/paper.yaml --frame 300 --only IOr/Bez Gr/RRT\n"
      "Writes robustness.csv (one row per rotation and method), robustness.md (mean share of "
      "planned points in free space per method) and robustness.png / robustness_<method>.png.");
  cmd->callback([&options, args] {
    auto logger = makeCliLogger(options);
    auto host = makeHost(options, logger);
    auto fail = [](const core::Status& s) {
      std::cerr << s.message() << "\n";
      throw Exit{1};
    };
    auto experiment = config::loadExperiment(args->file, *host);
    if (!experiment) fail(experiment.status());
    pipeline::RobustnessOptions opt;
    opt.frame = args->frame;
    opt.step_deg = args->step_deg;
    opt.only = args->only;
    if (!(opt.step_deg > 0.0 && opt.step_deg <= 180.0)) {
      char text[96];
      std::snprintf(text, sizeof text, "--step-deg %g: must be in (0, 180]", opt.step_deg);
      fail(core::invalidArgument(text));
    }
    if (opt.frame < 0) fail(core::invalidArgument("--frame must be >= 0"));
    // Check the pair selection before a run folder is created.
    if (auto pairs = pipeline::selectPairs(*experiment, opt.only); !pairs) fail(pairs.status());
    if (args->out.empty()) {
      auto dir = pipeline::createRunFolder("runs", experiment->name + "_robustness");
      if (!dir) fail(dir.status());
      opt.out_dir = dir.value();
    } else {
      opt.out_dir = args->out;
    }
    auto results = pipeline::runRobustness(*experiment, *host, opt, logger);
    if (!results) fail(results.status());
    std::cout << "output folder: " << opt.out_dir.string() << "\n"
              << "frame " << opt.frame << ", step " << opt.step_deg << " deg\n";
    for (const pipeline::RobustnessMethodResult& r : results.value()) {
      char line[256];
      std::snprintf(line, sizeof line,
                    "  %-14s inside free space: %5.1f %%  (%d plans, %d failed)\n",
                    r.method.c_str(), 100.0 * r.inside_share, r.plans, r.failed);
      std::cout << line;
    }
    std::cout << "summary: " << (opt.out_dir / "robustness.md").string() << "\n";
  });
}

}  // namespace
ORFIELD_CLI_COMMAND("robustness", setup);
}  // namespace orfield::cli
