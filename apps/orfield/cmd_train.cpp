// `orfield train`: trains the learned field (DeepOrField) from simulated towns into a run
// folder; Ctrl-C or SIGTERM checkpoints and stops, --resume goes on from the checkpoint.
#include <atomic>
#include <csignal>
#include <cstdio>
#include <iostream>

#include "command.hpp"
#include "orfield/learn/trainer.hpp"
#include "orfield/pipeline/records/run_folder.hpp"

namespace orfield::cli {
namespace {

std::atomic<bool> g_stop{false};

extern "C" void onStopSignal(int) { g_stop.store(true); }

struct TrainArgs {
  std::string file;
  std::string out;
  bool resume = false;
  bool no_progress = false;
};

std::string minutes(double s) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.0f min", s / 60.0);
  return buf;
}

void printProgress(const learn::TrainProgress& p, bool line_mode) {
  if (!p.message.empty()) {
    std::cerr << (line_mode ? "" : "\n") << "train: " << p.message << "\n";
    return;
  }
  char buf[256];
  std::snprintf(buf, sizeof(buf),
                "it %ld/%ld  loss %.4f  val %s  %.1f samples/s  data wait %.0f%%  ETA %s",
                p.iteration, p.iterations, p.loss,
                p.val_loss >= 0 ? std::to_string(p.val_loss).substr(0, 6).c_str() : "-",
                p.samples_per_s, 100.0 * p.data_wait_share, minutes(p.eta_s).c_str());
  if (line_mode)
    std::cerr << buf << "\n";
  else
    std::cerr << "\r" << buf << "   " << std::flush;
}

void setup(CLI::App& app, GlobalOptions& options) {
  auto* cmd = app.add_subcommand(
      "train", "Train the learned orientation field (DeepOrField) or the end-to-end baseline");
  auto args = std::make_shared<TrainArgs>();
  cmd->add_option("CONFIG", args->file, "Training YAML (configs/train/*.yaml)")->required();
  cmd->add_option("--out", args->out, "Run folder; default runs/<time>_<name>/");
  cmd->add_flag("--resume", args->resume, "Go on from the run folder's checkpoint.pt");
  cmd->add_flag("--no-progress", args->no_progress, "One progress line per log window, no \\r");
  cmd->footer(
      "Examples:\n"
      "  orfield train configs/train/deeporfield.yaml --out runs/train_lean\n"
      "  orfield train configs/train/deeporfield.yaml --out runs/train_lean --resume\n"
      "  orfield train configs/train/end_to_end.yaml --out runs/train_end_to_end\n"
      "The folder gets config.yaml, train.jsonl, loss.png, checkpoint.pt and, at the end,\n"
      "model.pt + model.json (copy both to models/ to ship them). Ctrl-C checkpoints first.");
  cmd->callback([&options, args] {
    (void)options;
    auto fail = [](const core::Status& s) {
      std::cerr << s.message() << "\n";
      throw Exit{1};
    };
    auto config = learn::TrainConfig::fromFile(args->file);
    if (!config) fail(config.status());
    std::filesystem::path out = args->out;
    if (out.empty()) {
      if (args->resume) fail(core::invalidArgument("--resume needs the run's --out folder"));
      auto folder = pipeline::createRunFolder("runs", config->name);
      if (!folder) fail(folder.status());
      out = *folder;
    }
    std::signal(SIGINT, onStopSignal);
    std::signal(SIGTERM, onStopSignal);
    const std::string command = "orfield train " + args->file + (args->resume ? " --resume" : "");
    const bool line_mode = args->no_progress;
    auto summary = learn::train(
        *config, out, args->resume, command,
        [line_mode](const learn::TrainProgress& p) { printProgress(p, line_mode); }, &g_stop);
    std::cerr << "\n";
    if (!summary) fail(summary.status());
    const auto& t = summary->card.training;
    if (!summary->finished) {
      std::cout << "stopped at iteration " << summary->iteration << " in " << out.string()
                << "; go on with --resume\n";
      throw Exit{130};
    }
    std::cout << "trained " << t.iterations << " iterations (" << t.samples << " samples, "
              << minutes(t.wall_s) << ", " << t.samples_per_s << " samples/s): loss "
              << t.final_train_loss << ", validation " << t.final_val_loss
              << (config->network.predictsTrajectory() ? " m" : " half-turns") << "\n"
              << "model: " << summary->model.string() << " (+ model.json)\n";
  });
}

}  // namespace
ORFIELD_CLI_COMMAND("train", setup);
}  // namespace orfield::cli
