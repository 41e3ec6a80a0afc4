// sim: builds the procedural town of a sim config and streams simulated LiDAR frames. Open loop
// it follows the planned ego route; closed loop it tracks the commanded trajectory with pure
// pursuit on a kinematic bicycle, counts an intervention whenever the vehicle leaves drivable
// space and resets it onto the lane. Poses and route are in the LiDAR frame of frame 0, as replay.
#include <cmath>
#include <memory>
#include <string>

#include "orfield/observe/observer.hpp"
#include "orfield/plugin/register.hpp"
#include "orfield/sim/sim_config.hpp"

namespace orfield_sim_driver {

using orfield::core::Status;
namespace sim = orfield::sim;

struct Params {
  std::string config;
  long long seed = -1;
  int frames = -1;
  bool closed_loop = false;
  double lookahead_m = 6.0;
  double wheelbase_m = 2.7;
  double max_steer_deg = 35.0;
  bool ground_truth = true;
  double future_length_m = 60.0;
  int full_observation_scans = 0;  // scans before and after the frame in the full observation
  int full_observation_step = 5;   // route poses between them

  Status validate() const {
    if (!(lookahead_m > 0))
      return orfield::core::invalidArgument("lookahead_m = " + std::to_string(lookahead_m) +
                                            " must be > 0");
    if (!(wheelbase_m > 0))
      return orfield::core::invalidArgument("wheelbase_m = " + std::to_string(wheelbase_m) +
                                            " must be > 0");
    if (!(max_steer_deg > 0 && max_steer_deg < 80))
      return orfield::core::invalidArgument("max_steer_deg = " + std::to_string(max_steer_deg) +
                                            " must be in (0, 80)");
    return Status::ok();
  }
};

class SimDriver : public orfield::plugin::Driver {
 public:
  Status configure(const orfield::plugin::PluginContext& context) override {
    const YAML::Node& p = context.params;
    params_.config = p["config"].as<std::string>();
    params_.seed = p["seed"].as<long long>();
    params_.frames = p["frames"].as<int>();
    params_.closed_loop = p["closed_loop"].as<bool>();
    params_.lookahead_m = p["lookahead_m"].as<double>();
    params_.wheelbase_m = p["wheelbase_m"].as<double>();
    params_.max_steer_deg = p["max_steer_deg"].as<double>();
    params_.ground_truth = p["ground_truth"].as<bool>();
    params_.future_length_m = p["future_length_m"].as<double>();
    params_.full_observation_scans = p["full_observation_scans"].as<int>();
    params_.full_observation_step = p["full_observation_step"].as<int>();
    logger_ = context.logger;
    ORFIELD_RETURN_IF_ERROR(params_.validate());
    if (!params_.config.empty()) {
      std::filesystem::path file = params_.config;
      if (file.is_relative() && !context.config_dir.empty()) file = context.config_dir / file;
      auto cfg = sim::loadSimConfig(file);
      if (!cfg) return cfg.status().withContext("sim driver");
      cfg_ = *cfg;
    }
    if (params_.seed >= 0) cfg_.seed = static_cast<std::uint64_t>(params_.seed);
    if (params_.frames > 0) cfg_.frames = params_.frames;
    auto town = sim::buildTown(cfg_.town, cfg_.seed);
    if (!town) return town.status().withContext("sim driver");
    town_ = std::make_unique<sim::Town>(std::move(*town));
    auto route = sim::planEgoRoute(*town_, cfg_.ego, cfg_.seed);
    if (!route) return route.status().withContext("sim driver");
    route_ = std::move(*route);
    auto lidar = sim::LidarSimulator::create(*town_, cfg_.lidar);
    if (!lidar) return lidar.status().withContext("sim driver");
    lidar_ = std::move(*lidar);
    const auto truth = town_->toRoadGraph(cfg_.anchor_lat_deg, cfg_.anchor_lon_deg);
    auto noisy = sim::applyOsmNoise(truth, route_.legs, cfg_.osm_noise, cfg_.seed);
    if (!noisy) return noisy.status().withContext("sim driver");
    origin_ = sim::sensorPose(*town_, route_.poses.front(), cfg_.lidar.mount_height_m);
    const orfield::core::Pose3 inv = origin_.inverse();
    orfield::core::Path local;
    for (const auto& q : noisy->route.points) {
      local.points.push_back(
          (inv * Eigen::Vector3d(q.x(), q.y(), origin_.translation().z())).head<2>());
    }
    guidance_ =
        std::make_shared<const orfield::core::Path>(orfield::core::resampleByArcLength(local, 0.5));
    state_ = route_.poses.front();
    return Status::ok();
  }

  Status next(orfield::core::Frame* frame) override {
    if (frame == nullptr) return orfield::core::invalidArgument("frame must not be null");
    if (!town_) return orfield::core::failedPrecondition("sim: next() before configure()");
    if (frame_ >= cfg_.frames || progress_ + 1 >= route_.poses.size()) {
      return {orfield::core::StatusCode::kEndOfData,
              "sim: route driven (" + std::to_string(frame_) + " frames, " +
                  std::to_string(interventions_) + " interventions)"};
    }
    if (!params_.closed_loop || !commanded_) {
      // Open loop, or no command yet: follow the planned route.
      if (frame_ > 0) ++progress_;
      state_ = route_.poses[progress_];
    }
    commanded_ = false;
    const orfield::core::Pose3 sensor = sim::sensorPose(*town_, state_, cfg_.lidar.mount_height_m);
    frame->sequence = cfg_.sequence;
    frame->index = frame_;
    frame->stamp_s = 0.1 * static_cast<double>(frame_);
    frame->pose = origin_.inverse() * sensor;
    frame->cloud = lidar_->scan(sensor, static_cast<std::uint64_t>(frame_) + cfg_.seed * 100003u);
    frame->route = guidance_;
    frame->ground_truth.reset();
    if (params_.ground_truth) {
      orfield::core::GroundTruth gt;
      const orfield::core::Pose2 inv = state_.inverse();
      double len = 0.0;
      gt.future_ego.points.push_back({0, 0});
      for (std::size_t k = progress_ + 1; k < route_.poses.size() && len < params_.future_length_m;
           ++k) {
        const Eigen::Vector2d q = inv.transform(route_.poses[k].translation());
        len += (q - gt.future_ego.points.back()).norm();
        gt.future_ego.points.push_back(q);
      }
      if (params_.full_observation_scans > 0) gt.full_observation = fullObservation(*frame);
      frame->ground_truth = std::move(gt);
    }
    ++frame_;
    return Status::ok();
  }

  // The oracles' full observation: scans simulated at the route poses before and after this one
  // (every full_observation_step poses), aggregated into this frame's sensor frame.
  orfield::core::PointCloud fullObservation(const orfield::core::Frame& current) const {
    std::vector<orfield::core::Frame> others;
    const long long n = params_.full_observation_scans, step = params_.full_observation_step;
    const long long last = static_cast<long long>(route_.poses.size()) - 1;
    for (long long k = -n; k <= n; ++k) {
      const long long i = static_cast<long long>(progress_) + k * step;
      if (k == 0 || i < 0 || i > last) continue;
      const orfield::core::Pose3 sensor = sim::sensorPose(
          *town_, route_.poses[static_cast<std::size_t>(i)], cfg_.lidar.mount_height_m);
      orfield::core::Frame f;
      f.pose = origin_.inverse() * sensor;
      f.cloud = lidar_->scan(sensor, static_cast<std::uint64_t>(i) * 7919u + cfg_.seed);
      others.push_back(std::move(f));
    }
    std::vector<const orfield::core::Frame*> ptrs;
    for (const auto& f : others) ptrs.push_back(&f);
    return orfield::observe::aggregateScans(current, ptrs);
  }

  // Pure pursuit on the commanded path for one 0.1 s step, at the route's speed profile.
  Status command(const orfield::core::Trajectory& planned) override {
    if (!params_.closed_loop)
      return {orfield::core::StatusCode::kUnimplemented, "sim: open loop (closed_loop: false)"};
    if (!town_) return orfield::core::failedPrecondition("sim: command() before configure()");
    const orfield::core::Path path = planned.toPath();
    Eigen::Vector2d target(params_.lookahead_m, 0.0);
    double acc = 0.0;
    for (std::size_t i = 1; i < path.size(); ++i) {
      acc += (path.points[i] - path.points[i - 1]).norm();
      target = path.points[i];
      if (acc >= params_.lookahead_m) break;
    }
    const double l2 = std::max(1e-6, target.squaredNorm());
    const double kappa = 2.0 * target.y() / l2;
    const double max_steer = params_.max_steer_deg * M_PI / 180.0;
    const double steer = std::clamp(std::atan(kappa * params_.wheelbase_m), -max_steer, max_steer);
    const double v = route_.speeds_mps[progress_];
    const int sub = 10;
    for (int s = 0; s < sub; ++s) {
      const double dt = 0.1 / sub;
      state_.x += v * std::cos(state_.yaw) * dt;
      state_.y += v * std::sin(state_.yaw) * dt;
      state_.yaw =
          orfield::core::wrapAngle(state_.yaw + v / params_.wheelbase_m * std::tan(steer) * dt);
    }
    // Progress along the route: the nearest pose ahead within a short window.
    std::size_t best = progress_;
    double best_d = 1e18;
    for (std::size_t k = progress_; k < std::min(route_.poses.size(), progress_ + 40); ++k) {
      const double d = (route_.poses[k].translation() - state_.translation()).squaredNorm();
      if (d < best_d) best_d = d, best = k;
    }
    progress_ = best;
    if (!town_->drivable(state_.x, state_.y)) {
      ++interventions_;
      if (logger_)
        logger_->warn(
            "sim: intervention {} at frame {}: vehicle left the road at ({:.1f}, {:.1f}); reset "
            "onto the lane",
            interventions_, frame_, state_.x, state_.y);
      progress_ = std::min(progress_ + 1, route_.poses.size() - 1);
      state_ = route_.poses[progress_];
    }
    commanded_ = true;
    return Status::ok();
  }

  std::int64_t frameCount() const override {
    if (!town_) return -1;
    return std::min<std::int64_t>(cfg_.frames, static_cast<std::int64_t>(route_.poses.size()) - 1);
  }

  int interventions() const { return interventions_; }

 private:
  Params params_;
  sim::SimConfig cfg_;
  std::unique_ptr<sim::Town> town_;
  sim::EgoRoute route_;
  std::unique_ptr<sim::LidarSimulator> lidar_;
  std::shared_ptr<const orfield::core::Path> guidance_;
  std::shared_ptr<spdlog::logger> logger_;
  orfield::core::Pose3 origin_ = orfield::core::Pose3::Identity();
  orfield::core::Pose2 state_;
  std::size_t progress_ = 0;
  int frame_ = 0;
  int interventions_ = 0;
  bool commanded_ = false;
};

}  // namespace orfield_sim_driver

ORFIELD_REGISTER_DRIVER(
    orfield_sim_driver::SimDriver, "sim",
    "Procedural town + LiDAR simulator; open loop or closed loop (pure pursuit)");
