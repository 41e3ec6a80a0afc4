// `orfield osm info FILE` and `orfield osm register --track --route --poses --calib --out`:
// OSM road graph statistics, and the GPS-to-poses route registration (geo::registerRoute).
#include <iostream>
#include <map>

#include "command.hpp"
#include "orfield/geo/road_graph.hpp"
#include "orfield/geo/route_registration.hpp"
#include "orfield/io/atomic_file.hpp"
#include "orfield/io/gps_csv.hpp"
#include "orfield/io/kitti_sequence.hpp"

namespace orfield::cli {
namespace {

[[noreturn]] void fail(const core::Status& st, int code = 1) {
  std::cerr << "orfield osm: " << st.message() << "\n";
  throw Exit{code};
}

void setup(CLI::App& app, GlobalOptions& /*options*/) {
  auto* osm = app.add_subcommand("osm", "OSM road graphs and route registration");
  osm->require_subcommand(1);
  osm->footer(
      "Examples:\n"
      "  orfield simulate configs/sim/european.yaml --out data/sim_eu --frames 1\n"
      "  orfield osm info data/sim_eu/sequences/00/map.osm\n"
      "  orfield osm register --track kitti_08.csv --route kitti_08_hmi.csv --poses poses.txt \\\n"
      "      --calib calib.txt --out guidance_osm.txt\n"
      "See `orfield osm info --help` and `orfield osm register --help`.");

  auto* info =
      osm->add_subcommand("info", "Read an OSM file (.osm, .osm.gz, .osm.pbf) and print its roads");
  auto file = std::make_shared<std::string>();
  info->add_option("FILE", *file, "OSM XML or PBF file")->required();
  info->footer(
      "Examples:\n"
      "  orfield simulate configs/sim/european.yaml --out data/sim_eu --frames 1\n"
      "  orfield osm info data/sim_eu/sequences/00/map.osm\n"
      "The simulator writes the OSM file of its town (map.osm) beside each sequence. Reads\n"
      ".osm, .osm.gz and .osm.pbf (e.g. an extract from download.geofabrik.de).");
  info->callback([file] {
    auto g = geo::readOsmRoads(*file);
    if (!g) fail(g.status());
    std::map<std::string, std::size_t> classes;
    std::size_t oneway = 0;
    for (const auto& w : g->ways) {
      ++classes[geo::highwayClassName(w.highway_class)];
      oneway += w.oneway ? 1 : 0;
    }
    std::cout << "ways " << g->ways.size() << ", nodes " << g->nodes.size() << ", length "
              << g->totalLengthM() / 1000.0 << " km, one-way " << oneway << ", anchor "
              << g->anchor_lat_deg << " " << g->anchor_lon_deg << "\n";
    for (const auto& [name, n] : classes) std::cout << "  " << name << ": " << n << "\n";
  });

  auto* reg = osm->add_subcommand("register",
                                  "Register a GPS route to a pose trajectory (guidance_osm.txt)");
  struct Opts {
    std::string track, route, poses, calib, times, out;
  };
  auto o = std::make_shared<Opts>();
  reg->add_option("--track", o->track, "GPS track CSV with times (kitti_NN.csv)")->required();
  reg->add_option("--route", o->route, "Route CSV, lat/lon in driving order (kitti_NN_hmi.csv)")
      ->required();
  reg->add_option("--poses", o->poses, "poses.txt (camera-0 convention)")->required();
  reg->add_option("--calib", o->calib, "calib.txt with Tr")->required();
  reg->add_option("--times", o->times, "times.txt (default: beside poses.txt)");
  reg->add_option("--out", o->out, "Output guidance_osm.txt (x y 0, LiDAR frame of scan 0, 0.5 m)")
      ->required();
  reg->footer(
      "Examples:\n"
      "  orfield osm register --track ../shared/data/kitti/gps/kitti_08.csv \\\n"
      "      --route ../shared/data/kitti/gps/kitti_08_hmi.csv \\\n"
      "      --poses ../shared/data/kitti/sequences/08/poses.txt \\\n"
      "      --calib ../shared/data/kitti/sequences/08/calib.txt --out /tmp/guidance_osm.txt");
  reg->callback([o] {
    auto track = io::readGpsCsv(o->track);
    if (!track) fail(track.status());
    auto route = io::readGpsCsv(o->route);
    if (!route) fail(route.status());
    auto cam = io::readPoses(o->poses);
    if (!cam) fail(cam.status());
    auto calib = io::readCalib(o->calib);
    if (!calib) fail(calib.status());
    const std::string times_file =
        o->times.empty() ? (std::filesystem::path(o->poses).parent_path() / "times.txt").string()
                         : o->times;
    auto times = io::readTimes(times_file);
    if (!times) fail(times.status());
    if (times->size() != cam->size()) {
      fail(core::invalidArgument(times_file + " has " + std::to_string(times->size()) +
                                 " times but " + o->poses + " has " + std::to_string(cam->size()) +
                                 " poses"));
    }
    auto r = geo::registerRoute(*track, *route, io::cameraToLidarPoses(*cam, calib->tr), *times);
    if (!r) fail(r.status());
    auto st = io::writeFileAtomic(o->out, io::formatGuidance(r->route));
    if (!st) fail(st);
    std::cout << "clock offset " << r->time_offset_s << " s, rotation "
              << r->enu_to_poses.yaw * 180.0 / M_PI << " deg, cross-track residual median "
              << r->median_residual_m << " m (p90 " << r->p90_residual_m
              << " m, time-matched median " << r->time_matched_median_m << " m) over " << r->matched
              << " poses\nwrote " << r->route.size() << " points (" << r->route.lengthM()
              << " m) to " << o->out << "\n";
  });
}

}  // namespace
ORFIELD_CLI_COMMAND("osm", setup);
}  // namespace orfield::cli
