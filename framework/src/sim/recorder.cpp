#include "orfield/sim/recorder.hpp"

#include <cstdio>

#include "orfield/io/atomic_file.hpp"
#include "orfield/io/kitti_scan.hpp"
#include "orfield/io/kitti_sequence.hpp"

namespace orfield::sim {
namespace {

// A map-frame polyline in the LiDAR frame of scan 0, horizontal (z of the sensor), 0.5 m apart.
core::Path toScan0(const core::Path& map, const core::Pose3& sensor0) {
  core::Path out;
  const core::Pose3 inv = sensor0.inverse();
  for (const auto& p : map.points) {
    out.points.push_back(
        (inv * Eigen::Vector3d(p.x(), p.y(), sensor0.translation().z())).head<2>());
  }
  return out.size() >= 2 ? core::resampleByArcLength(out, 0.5) : out;
}

}  // namespace

core::Expected<RecordSummary> recordSequence(const SimConfig& config,
                                             const std::filesystem::path& out,
                                             const std::function<void(int, int)>& progress) {
  auto town = buildTown(config.town, config.seed);
  if (!town) return town.status();
  auto route = planEgoRoute(*town, config.ego, config.seed);
  if (!route) return route.status();
  auto lidar = LidarSimulator::create(*town, config.lidar);
  if (!lidar) return lidar.status();
  const geo::RoadGraph truth = town->toRoadGraph(config.anchor_lat_deg, config.anchor_lon_deg);
  auto noisy = applyOsmNoise(truth, route->legs, config.osm_noise, config.seed);
  if (!noisy) return noisy.status();

  RecordSummary summary;
  summary.sequence_dir = out / "sequences" / config.sequence;
  const auto& dir = summary.sequence_dir;
  const int frames = std::min<int>(config.frames, static_cast<int>(route->poses.size()));
  std::vector<core::Pose3> exact, odom;
  std::vector<double> times;
  double points = 0.0;
  char name[32];
  for (int i = 0; i < frames; ++i) {
    const core::Pose3 pose =
        sensorPose(*town, route->poses[static_cast<std::size_t>(i)], config.lidar.mount_height_m);
    exact.push_back(pose);
    odom.push_back(sensorPose(*town, route->odometry[static_cast<std::size_t>(i)],
                              config.lidar.mount_height_m));
    times.push_back(route->stamps_s[static_cast<std::size_t>(i)]);
    const core::PointCloud cloud =
        (*lidar)->scan(pose, static_cast<std::uint64_t>(i) + config.seed * 100003u);
    points += static_cast<double>(cloud.size());
    std::snprintf(name, sizeof(name), "%06d", i);
    ORFIELD_RETURN_IF_ERROR(io::writeFileAtomic(dir / "velodyne" / (std::string(name) + ".bin"),
                                                io::encodeVelodyneBin(cloud)));
    ORFIELD_RETURN_IF_ERROR(io::writeFileAtomic(dir / "labels" / (std::string(name) + ".label"),
                                                io::encodeLabels(cloud)));
    if (progress) progress(i + 1, frames);
  }
  const io::KittiCalib calib = io::kittiOdometryCalib();
  ORFIELD_RETURN_IF_ERROR(io::writeFileAtomic(dir / "calib.txt", io::formatCalib(calib)));
  ORFIELD_RETURN_IF_ERROR(io::writeFileAtomic(dir / "times.txt", io::formatTimes(times)));
  ORFIELD_RETURN_IF_ERROR(io::writeFileAtomic(
      dir / "poses.txt", io::formatPoses(io::lidarToCameraPoses(odom, calib.tr))));
  ORFIELD_RETURN_IF_ERROR(io::writeFileAtomic(
      dir / "poses_truth.txt", io::formatPoses(io::lidarToCameraPoses(exact, calib.tr))));
  const core::Path guidance = toScan0(noisy->route, exact.front());
  const core::Path guidance_truth = toScan0(routeAlongWays(truth, route->legs), exact.front());
  ORFIELD_RETURN_IF_ERROR(
      io::writeFileAtomic(dir / "guidance_osm.txt", io::formatGuidance(guidance)));
  ORFIELD_RETURN_IF_ERROR(
      io::writeFileAtomic(dir / "guidance_osm_truth.txt", io::formatGuidance(guidance_truth)));
  auto xml = geo::writeOsmXml(noisy->graph);
  if (!xml) return xml.status();
  ORFIELD_RETURN_IF_ERROR(io::writeFileAtomic(dir / "map.osm", *xml));
  auto xml_truth = geo::writeOsmXml(truth);
  if (!xml_truth) return xml_truth.status();
  ORFIELD_RETURN_IF_ERROR(io::writeFileAtomic(dir / "map_truth.osm", *xml_truth));
  std::vector<core::Pose2> driven(route->poses.begin(), route->poses.begin() + frames);
  auto png = renderTownPng(*town, noisy->graph, noisy->route, driven);
  if (!png) return png.status();
  ORFIELD_RETURN_IF_ERROR(io::writeFileAtomic(dir / "town.png", *png));
  summary.frames = frames;
  summary.route_length_m = guidance.lengthM();
  summary.mean_points = frames > 0 ? points / frames : 0.0;
  summary.osm_offset_m = noisy->offset_m;
  summary.osm_rotation_deg = noisy->rotation_deg;
  return summary;
}

}  // namespace orfield::sim
