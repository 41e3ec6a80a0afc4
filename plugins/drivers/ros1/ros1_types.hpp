// The ros1 driver's plain data: what its ROS side (C++17: ROS 1 message headers do not compile as
// C++20) hands to the plugin (C++20, the framework) and back. No ROS type and no framework header
// appears here. Frames: `map` is the planning map frame (REP-105 map), the scan is in its own
// sensor frame (x forward, y left, z up); metres, seconds, radians.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

namespace orfield::ros1 {

// Field names of a sensor_msgs/PointCloud2 (Velodyne: x y z intensity ring time; Livox: x y z
// intensity tag line [timestamp]). `label` is optional (SemanticKITTI ids, orfield-bag writes it).
struct CloudFields {
  std::string x = "x";
  std::string y = "y";
  std::string z = "z";
  std::string intensity = "intensity";  // optional: 0 when the cloud has none
  std::string label = "label";          // optional
  double intensity_scale = 1.0;         // multiplies the intensity (1/255 for 0..255 sensors)
};

// A ROS time exactly (a double loses the nanoseconds of an epoch stamp, and tf and the vehicle
// match stamps exactly).
struct Stamp {
  std::uint32_t sec = 0;
  std::uint32_t nsec = 0;
  double seconds() const { return sec + nsec * 1e-9; }
};

// One converted scan: finite points only, 4 floats (x, y, z, intensity) per point.
struct Scan {
  Stamp stamp;
  double stamp_s = 0.0;  // stamp.seconds()
  std::string frame_id;
  std::vector<float> xyzi;
  std::vector<std::uint32_t> labels;  // empty, or one per point
  std::size_t dropped_nonfinite = 0;  // points with a NaN or inf coordinate, removed
  std::size_t points_in_message = 0;
};

// A GPS fix (sensor_msgs/NavSatFix, or a GPS CSV line): WGS-84 degrees, metres, the fix's stamp.
struct Fix {
  double stamp_s = 0.0;
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  double alt_m = 0.0;
};

struct Route {
  std::string frame_id;
  std::vector<Eigen::Vector2d> points;  // map frame [m]
};

// An arrow of the published OrField (map or ego frame as published): tail and unit direction.
struct Arrow {
  Eigen::Vector2d tail = Eigen::Vector2d::Zero();
  Eigen::Vector2d direction = Eigen::Vector2d::UnitX();
  double strength = 0.0;  // [0, 1]
};

// A free-space grid as nav_msgs/OccupancyGrid stores it: data[iy * width + ix], 0 free,
// 100 occupied; cell (0, 0) has its corner at `origin` (a pose in the published frame).
struct GridMsg {
  double resolution_m = 0.16;
  int width = 0;   // cells along the origin's x
  int height = 0;  // cells along the origin's y
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  std::vector<std::int8_t> data;
};

}  // namespace orfield::ros1

namespace orfield::ros1 {

// Where the scans, the pose and the route come from (bag and live alike).
struct SourceOptions {
  std::string points_topic = "/points";
  std::string route_topic = "/route";  // nav_msgs/Path; empty: the route comes from a file
  std::string odometry_topic;          // nav_msgs/Odometry; empty: the pose comes from tf
  std::string navsat_topic;            // sensor_msgs/NavSatFix; empty: no GPS from ROS
  std::string map_frame = "map";
  std::string lidar_frame;        // empty: the cloud's header.frame_id
  double pose_tolerance_s = 0.1;  // odometry farther than this from a scan's stamp is stale
  CloudFields fields;
};

}  // namespace orfield::ros1
