// orfield-bag: converts a SemanticKITTI-layout sequence (what `orfield simulate` writes, or
// KITTI) into a rosbag with the topics a vehicle publishes, so the ros1 driver can be tried with
// no vehicle (docs/deployment.md). Built and installed with the ros1 plugin; the CLI and the
// framework do not link ROS.
//
//   orfield-bag write SEQUENCE_DIR OUT.bag [--odometry TOPIC] [--lidar-z M] [--stamp-offset S]
//                                          [--frames N]
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "bag_writer.hpp"
#include "orfield/io/kitti_sequence_reader.hpp"

namespace {

constexpr const char* kUsage =
    "usage: orfield-bag write SEQUENCE_DIR OUT.bag [--odometry TOPIC] [--lidar-z M]\n"
    "                         [--stamp-offset S] [--frames N]\n"
    "  SEQUENCE_DIR  a SemanticKITTI-layout sequence folder (e.g. OUT/sequences/00 of orfield "
    "simulate)\n"
    "  writes /points (PointCloud2, Velodyne layout + label), /tf (map -> base_link),\n"
    "  /tf_static (base_link -> velodyne, z = --lidar-z, default 0), /route (nav_msgs/Path),\n"
    "  optionally nav_msgs/Odometry on TOPIC; stamps are the sequence times + --stamp-offset\n"
    "  (default 1 s: rosbag refuses time 0)\n";

struct Options {
  std::string sequence, out, odometry;
  double lidar_z = 0.0, stamp_offset = 1.0;
  long frames = -1;
};

bool parseNumber(const std::string& flag, const char* text, double* out) {
  char* end = nullptr;
  *out = std::strtod(text, &end);
  if (end == text || *end != '\0') {
    std::cerr << "orfield-bag: " << flag << " " << text << " is not a number\n";
    return false;
  }
  return true;
}

// Returns 0 when parsed, else the exit code (2: usage).
int parse(int argc, char** argv, Options* o) {
  std::vector<std::string> pos;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-h" || a == "--help") {
      std::cout << kUsage;
      std::exit(0);
    }
    const bool has_value = i + 1 < argc;
    double v = 0.0;
    if (a == "--odometry" && has_value) {
      o->odometry = argv[++i];
    } else if (a == "--lidar-z" && has_value) {
      if (!parseNumber(a, argv[++i], &o->lidar_z)) return 2;
    } else if (a == "--stamp-offset" && has_value) {
      if (!parseNumber(a, argv[++i], &o->stamp_offset)) return 2;
    } else if (a == "--frames" && has_value) {
      if (!parseNumber(a, argv[++i], &v) || v < 1) return 2;
      o->frames = static_cast<long>(v);
    } else if (!a.empty() && a[0] == '-') {
      std::cerr << "orfield-bag: unknown or incomplete option " << a << "\n" << kUsage;
      return 2;
    } else {
      pos.push_back(a);
    }
  }
  if (pos.size() != 3 || pos[0] != "write") {
    std::cerr << kUsage;
    return 2;
  }
  o->sequence = pos[1];
  o->out = pos[2];
  if (!(o->stamp_offset > 0.0)) {
    std::cerr << "orfield-bag: --stamp-offset must be > 0 (rosbag refuses time 0)\n";
    return 2;
  }
  return 0;
}

std::vector<float> flatten(const orfield::core::PointCloud& cloud) {
  std::vector<float> xyzi;
  xyzi.reserve(cloud.size() * 4);
  for (const auto& p : cloud.points) xyzi.insert(xyzi.end(), {p.x, p.y, p.z, p.intensity});
  return xyzi;
}

int write(const Options& o) {
  auto seq = orfield::io::KittiSequence::open(o.sequence);
  if (!seq) {
    std::cerr << "orfield-bag: " << seq.status().toString() << "\n";
    return 1;
  }
  if (!seq->hasScans() || !seq->route()) {
    std::cerr << "orfield-bag: " << o.sequence << " needs scans (velodyne/) and a route "
              << "(guidance_osm.txt)\n";
    return 1;
  }
  orfield::ros1::BagWriterOptions wo;
  wo.odometry_topic = o.odometry;
  wo.base_to_lidar.translation().z() = o.lidar_z;
  std::unique_ptr<orfield::ros1::BagWriter> w;
  std::string err = orfield::ros1::BagWriter::open(o.out, wo, &w);
  orfield::ros1::Route route;
  route.points = seq->route()->points;
  if (err.empty()) err = w->writeRoute(seq->times()[0] + o.stamp_offset, route);
  std::size_t n = seq->scanCount();
  if (o.frames > 0) n = std::min(n, static_cast<std::size_t>(o.frames));
  for (std::size_t i = 0; i < n && err.empty(); ++i) {
    auto cloud = seq->readScan(i);
    if (!cloud) {
      err = cloud.status().toString();
      break;
    }
    err = w->writeScan(seq->times()[i] + o.stamp_offset, seq->poses()[i], flatten(*cloud),
                       cloud->labels);
  }
  if (err.empty()) err = w->close();
  if (!err.empty()) {
    std::cerr << "orfield-bag: " << err << "\n";
    return 1;
  }
  std::cout << "orfield-bag: wrote " << n << " scans of " << o.sequence << " to " << o.out << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  const int rc = parse(argc, argv, &o);
  if (rc != 0) return rc;
  return write(o);
}
