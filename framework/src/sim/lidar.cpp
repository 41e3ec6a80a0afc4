#include "orfield/sim/lidar.hpp"

#include <embree3/rtcore.h>

#include <cmath>
#include <random>

namespace orfield::sim {

core::Status LidarParams::validate() const {
  if (model != "hdl64e" && model != "livox_mid360") {
    return core::invalidArgument("lidar.model = '" + model +
                                 "' is not one of hdl64e, livox_mid360");
  }
  if (!(mount_height_m >= 0.3 && mount_height_m <= 5.0))
    return core::invalidArgument("lidar.mount_height_m = " + std::to_string(mount_height_m) +
                                 " is outside [0.3, 5]");
  if (!(range_noise_m >= 0 && range_noise_m <= 0.5))
    return core::invalidArgument("lidar.range_noise_m = " + std::to_string(range_noise_m) +
                                 " is outside [0, 0.5]");
  if (!(dropout >= 0 && dropout < 1))
    return core::invalidArgument("lidar.dropout = " + std::to_string(dropout) +
                                 " is outside [0, 1)");
  if (!(max_range_m >= 0 && max_range_m <= 300))
    return core::invalidArgument("lidar.max_range_m = " + std::to_string(max_range_m) +
                                 " is outside [0, 300] (0 = model default)");
  if (!(min_range_m >= 0 && min_range_m < 10))
    return core::invalidArgument("lidar.min_range_m = " + std::to_string(min_range_m) +
                                 " is outside [0, 10)");
  if (!(azimuth_step_deg >= 0.05 && azimuth_step_deg <= 2.0))
    return core::invalidArgument("lidar.azimuth_step_deg = " + std::to_string(azimuth_step_deg) +
                                 " is outside [0.05, 2]");
  if (livox_points < 100 || livox_points > 200000)
    return core::invalidArgument("lidar.livox_points = " + std::to_string(livox_points) +
                                 " is outside [100, 200000]");
  return core::Status::ok();
}

core::Expected<LidarParams> lidarParamsFromYaml(const YAML::Node& node, const std::string& origin) {
  LidarParams p;
  if (!node) return p;
  if (!node.IsMap()) return core::invalidArgument(origin + ": lidar must be a map");
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    try {
      if (key == "model")
        p.model = kv.second.as<std::string>();
      else if (key == "mount_height_m")
        p.mount_height_m = kv.second.as<double>();
      else if (key == "range_noise_m")
        p.range_noise_m = kv.second.as<double>();
      else if (key == "dropout")
        p.dropout = kv.second.as<double>();
      else if (key == "max_range_m")
        p.max_range_m = kv.second.as<double>();
      else if (key == "min_range_m")
        p.min_range_m = kv.second.as<double>();
      else if (key == "azimuth_step_deg")
        p.azimuth_step_deg = kv.second.as<double>();
      else if (key == "livox_points")
        p.livox_points = kv.second.as<int>();
      else
        return core::invalidArgument(origin + ": unknown key lidar." + key);
    } catch (const YAML::Exception&) {
      return core::invalidArgument(origin + ": lidar." + key + " has the wrong type");
    }
  }
  ORFIELD_RETURN_IF_ERROR(p.validate().withContext(origin));
  return p;
}

std::vector<double> hdl64eElevationsDeg() {
  // Datasheet layout: upper block 32 lasers +2.0 .. -8.33 deg (1/3 deg apart), lower block 32
  // lasers -8.83 .. -24.33 deg (1/2 deg apart).
  std::vector<double> e;
  for (int i = 0; i < 32; ++i) e.push_back(2.0 - i * (10.33 / 31.0));
  for (int i = 0; i < 32; ++i) e.push_back(-8.83 - i * 0.5);
  return e;
}

struct LidarSimulator::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  LidarParams params;
  std::vector<std::uint16_t> labels;
  std::vector<float> reflectance;
  std::vector<Eigen::Vector3f> hdl_dirs;
  double max_range = 120.0;

  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

LidarSimulator::~LidarSimulator() = default;

core::Expected<std::unique_ptr<LidarSimulator>> LidarSimulator::create(const Town& town,
                                                                       const LidarParams& params) {
  ORFIELD_RETURN_IF_ERROR(params.validate());
  if (town.mesh.triangles.empty())
    return core::invalidArgument("LidarSimulator: the town has no geometry");
  std::unique_ptr<LidarSimulator> sim(new LidarSimulator());
  sim->impl_ = std::make_unique<Impl>();
  Impl& im = *sim->impl_;
  im.params = params;
  im.max_range =
      params.max_range_m > 0 ? params.max_range_m : (params.model == "hdl64e" ? 120.0 : 40.0);
  im.device = rtcNewDevice("threads=1");
  if (!im.device)
    return core::internalError("Embree: rtcNewDevice failed (error " +
                               std::to_string(rtcGetDeviceError(nullptr)) + ")");
  im.scene = rtcNewScene(im.device);
  RTCGeometry geom = rtcNewGeometry(im.device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0,
                                                        RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                        town.mesh.vertices.size()));
  for (std::size_t i = 0; i < town.mesh.vertices.size(); ++i) {
    v[3 * i] = town.mesh.vertices[i].x();
    v[3 * i + 1] = town.mesh.vertices[i].y();
    v[3 * i + 2] = town.mesh.vertices[i].z();
  }
  auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0,
                                                             RTC_FORMAT_UINT3, 3 * sizeof(unsigned),
                                                             town.mesh.triangles.size()));
  for (std::size_t i = 0; i < town.mesh.triangles.size(); ++i) {
    idx[3 * i] = static_cast<unsigned>(town.mesh.triangles[i].x());
    idx[3 * i + 1] = static_cast<unsigned>(town.mesh.triangles[i].y());
    idx[3 * i + 2] = static_cast<unsigned>(town.mesh.triangles[i].z());
  }
  rtcCommitGeometry(geom);
  // A static scene traced ~130k times per scan: a higher-quality BVH pays for its build.
  rtcSetSceneBuildQuality(im.scene, RTC_BUILD_QUALITY_HIGH);
  rtcAttachGeometry(im.scene, geom);
  rtcReleaseGeometry(geom);
  rtcCommitScene(im.scene);
  if (rtcGetDeviceError(im.device) != RTC_ERROR_NONE)
    return core::internalError("Embree: scene build failed");
  im.labels = town.mesh.labels;
  im.reflectance = town.mesh.reflectance;
  if (params.model == "hdl64e") {
    const auto elev = hdl64eElevationsDeg();
    const int steps = static_cast<int>(std::round(360.0 / params.azimuth_step_deg));
    im.hdl_dirs.reserve(static_cast<std::size_t>(steps) * elev.size());
    for (int a = 0; a < steps; ++a) {
      const double az =
          (180.0 - a * params.azimuth_step_deg) * M_PI / 180.0;  // KITTI order: starts behind
      for (double e : elev) {
        const double er = e * M_PI / 180.0;
        im.hdl_dirs.emplace_back(std::cos(er) * std::cos(az), std::cos(er) * std::sin(az),
                                 std::sin(er));
      }
    }
  }
  return sim;
}

std::vector<Eigen::Vector3f> LidarSimulator::rayDirections(std::uint64_t frame) const {
  const Impl& im = *impl_;
  if (im.params.model == "hdl64e") return im.hdl_dirs;
  // Livox Mid-360: a non-repetitive pattern from two incommensurate rotations; consecutive frames
  // continue the sequence, so coverage grows with integration time.
  std::vector<Eigen::Vector3f> dirs;
  const int n = im.params.livox_points;
  dirs.reserve(static_cast<std::size_t>(n));
  const double phi1 = 0.6180339887498949, phi2 = 0.7548776662466927;
  for (int k = 0; k < n; ++k) {
    const double g = static_cast<double>(frame) * n + k;
    const double az = 2 * M_PI * std::fmod(g * phi1, 1.0);
    const double u = std::fmod(g * phi2, 1.0);
    const double el = (-7.0 + 59.0 * (0.5 - 0.5 * std::cos(M_PI * u))) * M_PI / 180.0;
    dirs.emplace_back(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  }
  return dirs;
}

core::PointCloud LidarSimulator::scan(const core::Pose3& sensor_pose, std::uint64_t frame) const {
  const Impl& im = *impl_;
  std::vector<Eigen::Vector3f> livox;
  const std::vector<Eigen::Vector3f>* dirs = &im.hdl_dirs;
  if (im.params.model != "hdl64e") {
    livox = rayDirections(frame);
    dirs = &livox;
  }
  std::mt19937 rng(static_cast<std::uint32_t>(frame * 2654435761u + 17));
  std::normal_distribution<float> noise(0.f, static_cast<float>(im.params.range_noise_m));
  std::uniform_real_distribution<float> u01(0.f, 1.f);
  const Eigen::Matrix3f rot = sensor_pose.linear().cast<float>();
  const Eigen::Vector3f org = sensor_pose.translation().cast<float>();
  core::PointCloud cloud;
  cloud.points.reserve(dirs->size());
  cloud.labels.reserve(dirs->size());
  // All rays of the scan in one coherent stream (a spinning LiDAR's rays are neighbours in
  // direction and share the origin): Embree traces them as packets, faster than one by one.
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  const float min_r = static_cast<float>(im.params.min_range_m);
  thread_local std::vector<RTCRayHit> rays;
  rays.resize(dirs->size());
  for (std::size_t k = 0; k < dirs->size(); ++k) {
    const Eigen::Vector3f d = rot * (*dirs)[k];
    RTCRayHit& rh = rays[k];
    rh.ray.org_x = org.x();
    rh.ray.org_y = org.y();
    rh.ray.org_z = org.z();
    rh.ray.dir_x = d.x();
    rh.ray.dir_y = d.y();
    rh.ray.dir_z = d.z();
    rh.ray.tnear = min_r;
    rh.ray.tfar = static_cast<float>(im.max_range);
    rh.ray.mask = 0xFFFFFFFFu;
    rh.ray.flags = 0;
    rh.ray.time = 0.f;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  }
  rtcIntersect1M(im.scene, &ctx, rays.data(), static_cast<unsigned>(rays.size()),
                 sizeof(RTCRayHit));
  for (std::size_t k = 0; k < dirs->size(); ++k) {
    const Eigen::Vector3f& d_sensor = (*dirs)[k];
    const RTCRayHit& rh = rays[k];
    const Eigen::Vector3f d(rh.ray.dir_x, rh.ray.dir_y, rh.ray.dir_z);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) continue;
    if (u01(rng) < im.params.dropout) continue;
    const Eigen::Vector3f ng(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z);
    const float cos_inc = std::abs(ng.normalized().dot(d));
    // Grazing returns are weak and often lost.
    if (cos_inc < 0.05f && u01(rng) < 0.7f) continue;
    const float r = rh.ray.tfar + noise(rng);
    const Eigen::Vector3f p = d_sensor * r;
    const float refl = im.reflectance[rh.hit.primID];
    float inten =
        refl * (0.75f + 0.25f * cos_inc) * std::exp(-r / 200.f) + 0.06f * (u01(rng) - 0.5f);
    inten = std::clamp(inten, 0.f, 1.f);
    cloud.points.push_back({p.x(), p.y(), p.z(), inten});
    cloud.labels.push_back(im.labels[rh.hit.primID]);
  }
  return cloud;
}

}  // namespace orfield::sim
