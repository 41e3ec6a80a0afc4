// `orfield route-error --sequence DIR`: the OSM route error of a KITTI-layout sequence (real or
// recorded by the simulator): lateral offset, heading error, local-target offset and route gaps
// of guidance_osm.txt against the poses (eval::measureRouteError).
#include <filesystem>
#include <iostream>

#include "command.hpp"
#include "orfield/eval/route_error.hpp"
#include "orfield/io/atomic_file.hpp"
#include "orfield/io/kitti_sequence.hpp"
#include "orfield/io/kitti_sequence_reader.hpp"

namespace orfield::cli {
namespace {

struct RouteErrorOptions {
  std::string sequence, poses, guidance, json_out;
  bool json = false, per_frame = false;
  eval::RouteErrorParams params;
};

[[noreturn]] void fail(const core::Status& st) {
  std::cerr << "orfield route-error: " << st.message() << "\n";
  throw Exit{1};
}

void setup(CLI::App& app, GlobalOptions& /*options*/) {
  auto* cmd = app.add_subcommand(
      "route-error", "OSM route error of a sequence: lateral offset, heading, target, gaps");
  auto o = std::make_shared<RouteErrorOptions>();
  cmd->add_option("--sequence", o->sequence, "KITTI-layout sequence folder (…/sequences/NN)")
      ->required();
  cmd->add_option("--poses", o->poses,
                  "Other camera-0 poses file (e.g. the simulator's poses_truth.txt)");
  cmd->add_option("--guidance", o->guidance, "Other route file (e.g. guidance_osm_truth.txt)");
  cmd->add_option("--lookahead-m", o->params.lookahead_m, "Local target distance along the route")
      ->capture_default_str();
  cmd->add_option("--gap-m", o->params.gap_m, "A pose farther than this is in a route gap")
      ->capture_default_str();
  cmd->add_flag("--json", o->json, "Print JSON instead of the table");
  cmd->add_flag("--per-frame", o->per_frame, "With --json: every frame's values too");
  cmd->add_option("--json-out", o->json_out, "Also write the JSON (with frames) to this file");
  cmd->footer(
      "Examples:\n"
      "  orfield route-error --sequence ../shared/data/kitti/sequences/08\n"
      "  orfield simulate configs/sim/suburban.yaml --out /tmp/sim --frames 400 --seed 11\n"
      "  orfield route-error --sequence /tmp/sim/sequences/00 \\\n"
      "      --poses /tmp/sim/sequences/00/poses_truth.txt --json");
  cmd->callback([o] {
    auto seq = io::KittiSequence::open(o->sequence);
    if (!seq) fail(seq.status());
    std::vector<core::Pose3> poses3 = seq->poses();
    if (!o->poses.empty()) {
      auto cam = io::readPoses(o->poses);
      if (!cam) fail(cam.status());
      poses3 = io::cameraToLidarPoses(*cam, seq->calib().tr);
    }
    core::Path route;
    if (!o->guidance.empty()) {
      auto r = io::readGuidance(o->guidance);
      if (!r) fail(r.status());
      route = *r;
    } else if (seq->route()) {
      route = *seq->route();
    } else {
      fail(core::invalidArgument(o->sequence + " has no guidance_osm.txt (use --guidance)"));
    }
    std::vector<core::Pose2> poses;
    poses.reserve(poses3.size());
    for (const auto& p : poses3) poses.push_back(core::toPose2(p));
    auto report = eval::measureRouteError(poses, route, o->params);
    if (!report) fail(report.status().withContext(o->sequence));
    if (!o->json_out.empty()) {
      auto st = io::writeFileAtomic(o->json_out, eval::formatRouteErrorJson(*report, true));
      if (!st.isOk()) fail(st);
    }
    if (o->json) {
      std::cout << eval::formatRouteErrorJson(*report, o->per_frame);
    } else {
      std::cout << eval::formatRouteErrorTable(*report, o->sequence);
    }
  });
}

}  // namespace
ORFIELD_CLI_COMMAND("route-error", setup);
}  // namespace orfield::cli
