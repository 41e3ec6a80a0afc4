// `orfield simulate CONFIG --out DIR [--frames 0:N | N] [--seed S]`: records a simulated sequence
// in the SemanticKITTI layout (sim::recordSequence); progress on the terminal.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>

#include "command.hpp"
#include "orfield/pipeline/settings/selection.hpp"
#include "orfield/sim/recorder.hpp"

namespace orfield::cli {
namespace {

void setup(CLI::App& app, GlobalOptions& /*options*/) {
  auto* cmd =
      app.add_subcommand("simulate", "Record a simulated town drive in the SemanticKITTI layout");
  struct Opts {
    std::string config, out, frames;
    long long seed = -1;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("CONFIG", o->config, "Simulator config (configs/sim/*.yaml)")->required();
  cmd->add_option("--out", o->out, "Output root; writes OUT/sequences/NN/")->required();
  cmd->add_option("--frames", o->frames,
                  "Frames to record, as everywhere: 0:N or N (the first N frames; a drive is "
                  "recorded from its start); default: the config's");
  cmd->add_option("--seed", o->seed, "Seed (default: the config's)");
  cmd->footer(
      "Examples:\n"
      "  orfield simulate configs/sim/european.yaml --out data/sim_eu --frames 200\n"
      "  orfield simulate configs/sim/suburban.yaml --out data/sim_sub --seed 7\n"
      "Writes velodyne/*.bin, labels/*.label, poses.txt (+calib.txt, KITTI Tr), times.txt,\n"
      "guidance_osm.txt (noisy OSM route), guidance_osm_truth.txt, map.osm, map_truth.osm,\n"
      "poses_truth.txt and town.png; every file atomically.");
  cmd->callback([o] {
    auto cfg = sim::loadSimConfig(o->config);
    if (!cfg) {
      std::cerr << "orfield simulate: " << cfg.status().message() << "\n";
      throw Exit{kExitError};
    }
    if (!o->frames.empty()) {
      auto frames = pipeline::FrameSelection::parse(o->frames);
      if (frames &&
          (frames->begin != 0 || frames->step != 1 || frames->end < 0 || frames->end > 1000000)) {
        frames = core::invalidArgument("--frames '" + o->frames +
                                       "': simulate records a drive from its start, so only 0:N "
                                       "or N (the first N frames, N <= 1000000)");
      }
      if (!frames) {
        std::cerr << "orfield simulate: " << frames.status().message()
                  << " (leave it out for the config's " << cfg->frames << ")\n";
        throw Exit{kExitUsage};
      }
      cfg->frames = static_cast<int>(frames->end);
    }
    if (o->seed >= 0) cfg->seed = static_cast<std::uint64_t>(o->seed);
    const bool tty = ::isatty(2);
    const auto t0 = std::chrono::steady_clock::now();
    auto progress = [&](int done, int total) {
      const double el =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double rate = done / std::max(1e-9, el);
      if (tty || done % 20 == 0 || done == total) {
        std::fprintf(stderr, "%sframe %d/%d  %.1f frames/s  ETA %.0f s%s", tty ? "\r" : "", done,
                     total, rate, (total - done) / std::max(rate, 1e-9), tty ? "" : "\n");
        std::fflush(stderr);
      }
    };
    auto summary = sim::recordSequence(*cfg, o->out, progress);
    if (tty) std::fprintf(stderr, "\n");
    if (!summary) {
      std::cerr << "orfield simulate: " << summary.status().message() << "\n";
      throw Exit{1};
    }
    std::cout << "wrote " << summary->frames << " frames to " << summary->sequence_dir.string()
              << "\n  mean points per scan " << summary->mean_points << "\n  guidance route "
              << summary->route_length_m << " m, OSM offset " << summary->osm_offset_m
              << " m, rotation " << summary->osm_rotation_deg << " deg\n";
  });
}

}  // namespace
ORFIELD_CLI_COMMAND("simulate", setup);
}  // namespace orfield::cli
