// `orfield serve`: the online loop of one method on the experiment's driver
// (pipeline/runners/serve.hpp: the contract with the driver, the watchdog, the record). SIGINT /
// SIGTERM end it with a final stop and exit 130; a second signal exits 130 at once (a planner that
// does not return).
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <iostream>

#include "command.hpp"
#include "orfield/config/experiment.hpp"
#include "orfield/pipeline/records/run_folder.hpp"
#include "orfield/pipeline/runners/serve.hpp"

namespace orfield::cli {
namespace {

std::atomic<bool> g_stop{false};

extern "C" void onServeSignal(int) {
  if (g_stop.exchange(true)) _exit(kExitInterrupted);  // the second signal
}

struct ServeArgs {
  std::string file, out, method;
  double deadline_ms = 100.0;
  long long max_cycles = -1;
  int max_errors = pipeline::FrameStream::kMaxConsecutiveFailures;  // the runners' one limit
};

void addOptions(CLI::App* cmd, ServeArgs* args) {
  cmd->add_option("CONFIG", args->file, "Experiment YAML (its driver: and the method's plugins)")
      ->required();
  cmd->add_option("--method", args->method,
                  "The method to serve: FIELD/PLANNER (or a planner id); needed when the config "
                  "has more than one");
  cmd->add_option("--deadline-ms", args->deadline_ms,
                  "Scan arrival to command [ms]; a later cycle re-sends the last good path once, "
                  "then stops")
      ->capture_default_str();
  cmd->add_option("--out", args->out,
                  "Run folder (created; must not hold a serve.jsonl); default: a new "
                  "runs/<time>_<name>/ and runs/latest");
  cmd->add_option("--max-cycles", args->max_cycles, "Stop after N cycles (default: no limit)");
  cmd->add_option("--max-errors", args->max_errors,
                  "Driver errors in a row (not timeouts) that end serve with exit 1")
      ->capture_default_str();
  cmd->footer(
      "Examples:\n"
      "  orfield serve configs/serve/sim.yaml --method IOr/Bez --max-cycles 300 --out /tmp/serve\n"
      "  orfield serve configs/serve/sim.yaml --method DOr/Bez --deadline-ms 100\n"
      "Writes serve.jsonl (one record per cycle), serve_summary.json (cycles, late, failed, "
      "stops, median/p95/max cycle ms), config.yaml and run.json. Ctrl-C or SIGTERM: a final "
      "stop, exit 130. Exit 1: serve could not start, or too many driver errors in a row.");
}

core::Expected<pipeline::ServeOptions> optionsOf(const ServeArgs& args) {
  pipeline::ServeOptions opt;
  opt.method = args.method;
  opt.loop.deadline_ms = args.deadline_ms;
  opt.loop.max_cycles = args.max_cycles;
  opt.loop.max_consecutive_errors = args.max_errors;
  opt.loop.stop = &g_stop;
  if (args.max_cycles == 0 || args.max_cycles < -1)
    return core::invalidArgument("--max-cycles must be >= 1");
  if (args.max_errors < 1) return core::invalidArgument("--max-errors must be >= 1");
  if (!(args.deadline_ms > 0.0)) return core::invalidArgument("--deadline-ms must be > 0");
  return opt;
}

core::Expected<std::filesystem::path> outDir(const ServeArgs& args, const std::string& name) {
  if (args.out.empty()) return pipeline::createRunFolder("runs", name);
  std::error_code ec;
  std::filesystem::create_directories(args.out, ec);
  if (ec) return core::ioError(args.out + ": cannot create: " + ec.message());
  return std::filesystem::path(args.out);
}

void setup(CLI::App& app, GlobalOptions& options) {
  auto* cmd = app.add_subcommand(
      "serve", "Online loop: one method plans every scan of the driver within a deadline");
  auto args = std::make_shared<ServeArgs>();
  addOptions(cmd, args.get());
  cmd->callback([&options, args] {
    auto fail = [](const core::Status& s) {
      std::cerr << s.message() << "\n";
      throw Exit{kExitError};
    };
    auto opt = optionsOf(*args);
    if (!opt) fail(opt.status());
    std::signal(SIGINT, onServeSignal);
    std::signal(SIGTERM, onServeSignal);
    auto logger = makeCliLogger(options);
    auto host = makeHost(options, logger);
    auto experiment = config::loadExperiment(args->file, *host);
    if (!experiment) fail(experiment.status());
    auto dir = outDir(*args, experiment->name);
    if (!dir) fail(dir.status());
    opt->out_dir = dir.value();
    auto summary = pipeline::runServe(*experiment, *host, opt.value(), logger);
    if (!summary) fail(summary.status());
    std::cout << "run folder: " << opt->out_dir.string() << "\n"
              << pipeline::summaryLine(summary.value()) << "\n"
              << "summary: " << (opt->out_dir / "serve_summary.json").string() << "\n";
    if (summary->end == pipeline::ServeEnd::kSignal) throw Exit{kExitInterrupted};
    if (summary->end == pipeline::ServeEnd::kErrors) {
      std::cerr << "serve ended: " << summary->end_reason << "\n";
      throw Exit{kExitError};
    }
  });
}

}  // namespace
ORFIELD_CLI_COMMAND("serve", setup);
}  // namespace orfield::cli
