// LiDAR simulator: ray-casts a sensor model into a Town with Embree 3. Models: Velodyne HDL-64E
// (64 lasers, datasheet elevation layout +2.0 to -24.33 deg, 0.1728 deg azimuth at 10 Hz, 120 m)
// and Livox Mid-360 (non-repetitive pattern, -7 to 52 deg, 40 m). Points in the sensor frame
// [m], intensity in [0, 1] from reflectance and incidence, labels SemanticKITTI ids.
#pragma once

#include <yaml-cpp/yaml.h>

#include <memory>
#include <string>
#include <vector>

#include "orfield/core/expected.hpp"
#include "orfield/core/point_cloud.hpp"
#include "orfield/core/pose.hpp"
#include "orfield/export.hpp"
#include "orfield/sim/town.hpp"

namespace orfield::sim {

struct LidarParams {
  std::string model = "hdl64e";  // hdl64e | livox_mid360
  double mount_height_m = 1.73;  // above the ground (KITTI)
  double range_noise_m = 0.02;   // 1-sigma
  double dropout = 0.02;         // probability a return is lost
  double max_range_m = 0.0;      // 0 = the model's (120 m / 40 m)
  double min_range_m = 2.5;      // returns closer are dropped (own car)
  double azimuth_step_deg = 0.1728;
  int livox_points = 20000;  // per 0.1 s frame

  core::Status validate() const;
};

ORFIELD_API core::Expected<LidarParams> lidarParamsFromYaml(const YAML::Node& node,
                                                            const std::string& origin);

// The 64 elevation angles [deg] of the HDL-64E, upper block first.
ORFIELD_API std::vector<double> hdl64eElevationsDeg();

class ORFIELD_API LidarSimulator {
 public:
  static core::Expected<std::unique_ptr<LidarSimulator>> create(const Town& town,
                                                                const LidarParams& params);
  ~LidarSimulator();
  // One scan from `sensor_pose` (sensor frame -> map). `frame` seeds noise and the Livox pattern.
  core::PointCloud scan(const core::Pose3& sensor_pose, std::uint64_t frame) const;
  // Ray directions of one scan in the sensor frame (unit vectors), for tests.
  std::vector<Eigen::Vector3f> rayDirections(std::uint64_t frame) const;

 private:
  LidarSimulator() = default;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace orfield::sim
