// KITTI odometry sequence text files: `poses.txt` (one 3x4 row-major camera-0 pose per line),
// `calib.txt` (`P0:`..`P3:`, `Tr:` 3x4 matrices; Tr maps velodyne points into camera 0),
// `times.txt` (seconds, one per line) and the paper's `guidance_osm.txt` (x y z per line, metres
// in the LiDAR frame of scan 0, z = 0, 0.5 m spacing).
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "orfield/core/expected.hpp"
#include "orfield/core/path.hpp"
#include "orfield/core/pose.hpp"
#include "orfield/export.hpp"

namespace orfield::io {

struct KittiCalib {
  std::map<std::string, Eigen::Matrix<double, 3, 4>> matrices;  // every "KEY:" line
  Eigen::Matrix4d tr = Eigen::Matrix4d::Identity();             // velodyne -> camera 0
};

// The KITTI odometry Tr (sequences 00-02 and 13-21 share it): what the simulator writes.
ORFIELD_API KittiCalib kittiOdometryCalib();

// Sanity bounds of the readers (issue 16 item 8). A pose translation or route coordinate beyond
// 1e7 m (10 000 km: no drive leaves that far from its scan 0) is an error naming the file and
// line; so is a guidance route vertex more than 1 km from the previous one (the file is sampled
// every 0.5 m; OSM ways are densified before they are written).
inline constexpr double kMaxPlausibleCoordinate_m = 1e7;
inline constexpr double kMaxGuidanceSegment_m = 1000.0;

ORFIELD_API core::Expected<KittiCalib> readCalib(const std::filesystem::path& file);
// Camera-0 poses as 4x4 matrices (rows of 12 numbers, bottom row 0 0 0 1 implied). Each must be
// a rigid transform: finite numbers and a rotation that is orthonormal with determinant +1 to
// 1e-3, a translation within kMaxPlausibleCoordinate_m; anything else is an error naming the file
// and line.
ORFIELD_API core::Expected<std::vector<Eigen::Matrix4d>> readPoses(
    const std::filesystem::path& file);
ORFIELD_API core::Expected<std::vector<double>> readTimes(const std::filesystem::path& file);
// The route (x y [z] per line): finite, plausible coordinates, consecutive vertices at most
// kMaxGuidanceSegment_m apart, at least 2 points.
ORFIELD_API core::Expected<core::Path> readGuidance(const std::filesystem::path& file);

// LiDAR poses in the LiDAR frame of scan 0, as SemanticKITTI: Tr^-1 * P0^-1 * Pi * Tr.
ORFIELD_API std::vector<core::Pose3> cameraToLidarPoses(const std::vector<Eigen::Matrix4d>& camera,
                                                        const Eigen::Matrix4d& tr);
// The inverse: camera-0 poses for LiDAR poses in any frame (made relative to pose 0 first).
ORFIELD_API std::vector<Eigen::Matrix4d> lidarToCameraPoses(const std::vector<core::Pose3>& lidar,
                                                            const Eigen::Matrix4d& tr);

// Text of each file, in the formats the readers accept (and KITTI tools expect).
ORFIELD_API std::string formatPoses(const std::vector<Eigen::Matrix4d>& camera);
ORFIELD_API std::string formatCalib(const KittiCalib& calib);
ORFIELD_API std::string formatTimes(const std::vector<double>& times_s);
ORFIELD_API std::string formatGuidance(const core::Path& route);

}  // namespace orfield::io
