// sim: builds the procedural town of a sim config and streams simulated LiDAR frames. Open loop
// it follows the planned ego route; closed loop (`closed_loop: true`) a kinematic car (the sim
// config's `vehicle:`) tracks each commanded trajectory from the time it becomes available, and a
// safety driver (`interventions:`) puts it back on the reference whenever it fails; every frame
// then carries a DriveReport. `route: tour` drives a closed tour of the town from start k of n.
// Poses and route are in the LiDAR frame of frame 0 (as replay), or the town's frame
// (`map_frame: town`). Open loop it seeks (plugin/frame_access.hpp): frame i is route pose i, its
// scan and full-observation scans are seeded by their own index, and the OSM noise is drawn once
// at configure, so nothing of a frame depends on the frames simulated before it.
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "orfield/observe/observer.hpp"
#include "orfield/plugin/frame_access.hpp"
#include "orfield/plugin/register.hpp"
#include "orfield/sim/closed_loop.hpp"
#include "orfield/sim/sim_config.hpp"

namespace orfield_sim_driver {

using orfield::core::Status;
namespace core = orfield::core;
namespace sim = orfield::sim;

struct Params {
  std::string config;
  long long seed = -1;
  int frames = -1;
  bool closed_loop = false;
  std::string route = "ego";  // ego | tour
  int start = 0, starts = 1;
  double tour_coverage = 0.9;
  std::string map_frame = "first_pose";  // first_pose | town
  bool ground_truth = true;
  double future_length_m = 60.0;
  int full_observation_scans = 0;  // scans before and after the frame in the full observation
  int full_observation_step = 5;   // route poses between them

  Status read(const YAML::Node& p) {
    config = p["config"].as<std::string>();
    seed = p["seed"].as<long long>();
    frames = p["frames"].as<int>();
    closed_loop = p["closed_loop"].as<bool>();
    route = p["route"].as<std::string>();
    start = p["start"].as<int>();
    starts = p["starts"].as<int>();
    tour_coverage = p["tour_coverage"].as<double>();
    map_frame = p["map_frame"].as<std::string>();
    ground_truth = p["ground_truth"].as<bool>();
    future_length_m = p["future_length_m"].as<double>();
    full_observation_scans = p["full_observation_scans"].as<int>();
    full_observation_step = p["full_observation_step"].as<int>();
    if (route != "ego" && route != "tour")
      return core::invalidArgument("route = '" + route + "': expected ego or tour");
    if (map_frame != "first_pose" && map_frame != "town")
      return core::invalidArgument("map_frame = '" + map_frame + "': expected first_pose or town");
    if (start >= starts)
      return core::invalidArgument("start = " + std::to_string(start) + ": must be < starts (" +
                                   std::to_string(starts) + ")");
    return Status::ok();
  }
};

class SimDriver : public orfield::plugin::Driver {
 public:
  Status configure(const orfield::plugin::PluginContext& context) override {
    ORFIELD_RETURN_IF_ERROR(params_.read(context.params));
    logger_ = context.logger;
    ORFIELD_RETURN_IF_ERROR(loadConfig(context));
    auto town = sim::buildTown(cfg_.town, cfg_.seed);
    if (!town) return town.status().withContext("sim driver");
    town_ = std::make_unique<sim::Town>(std::move(*town));
    auto route = params_.route == "tour"
                     ? sim::planTourRoute(*town_, cfg_.ego, cfg_.seed, params_.start,
                                          params_.starts, params_.tour_coverage)
                     : sim::planEgoRoute(*town_, cfg_.ego, cfg_.seed);
    if (!route) return route.status().withContext("sim driver");
    route_ = std::move(*route);
    auto lidar = sim::LidarSimulator::create(*town_, cfg_.lidar);
    if (!lidar) return lidar.status().withContext("sim driver");
    lidar_ = std::move(*lidar);
    ORFIELD_RETURN_IF_ERROR(makeGuidance());
    if (params_.closed_loop) startClosedLoop();
    state_ = route_.poses.front();
    return Status::ok();
  }

  Status next(core::Frame* frame) override {
    if (frame == nullptr) return core::invalidArgument("frame must not be null");
    if (!town_) return core::failedPrecondition("sim: next() before configure()");
    if (frame_ >= cfg_.frames || (!drive_ && progress_ + 1 >= route_.poses.size())) {
      return {core::StatusCode::kEndOfData, "sim: route driven (" + std::to_string(frame_) +
                                                " frames, " + std::to_string(interventions_) +
                                                " interventions)"};
    }
    const bool pose_only = orfield::plugin::isPoseOnlyRequest(*frame);
    frame->drive.reset();
    if (drive_) {
      frame->drive = advanceClosedLoop();
    } else {
      if (frame_ > 0) ++progress_;
      state_ = route_.poses[progress_];
    }
    fillPose(frame);
    if (!pose_only) fillScans(frame);
    ++frame_;
    return Status::ok();
  }

  // Open loop only: frame `position` is route pose `position` (closed loop, the car's state
  // depends on every command before it: kUnimplemented, the runner reads sequentially).
  Status seek(std::int64_t position) override {
    if (!town_) return core::failedPrecondition("sim: seek() before configure()");
    if (drive_) {
      return {core::StatusCode::kUnimplemented,
              "sim: closed loop cannot seek (the car's state depends on the commands before)"};
    }
    if (position < 0)
      return core::invalidArgument("sim: seek(" + std::to_string(position) + "): must be >= 0");
    const std::int64_t p = std::min<std::int64_t>(position, frameCount());
    frame_ = static_cast<int>(p);
    progress_ = p > 0 ? static_cast<std::size_t>(p - 1) : 0;  // next() advances it to p
    return Status::ok();
  }

  // Closed loop: the trajectory (ego frame of the last frame) takes effect at stamps_s.front()
  // when given (the planning latency), else at once; the next scan comes at the first scan time
  // after that.
  Status command(const core::Trajectory& planned) override {
    if (!params_.closed_loop)
      return {core::StatusCode::kUnimplemented, "sim: open loop (closed_loop: false)"};
    if (!drive_) return core::failedPrecondition("sim: command() before configure()");
    const double available = planned.stamps_s.empty() ? time_s_ : planned.stamps_s.front();
    if (!std::isfinite(available) || available < time_s_)
      return core::invalidArgument("sim: command() stamp " + std::to_string(available) +
                                   " s lies before the frame's time " + std::to_string(time_s_));
    drive_->command(planned.toPath(), state_, available);
    const double late_by = available - time_s_;
    next_scan_s_ = time_s_ + kScanPeriodS * std::max(1.0, std::ceil(late_by / kScanPeriodS - 1e-9));
    return Status::ok();
  }

  std::int64_t frameCount() const override {
    if (!town_) return -1;
    if (drive_) return cfg_.frames;
    // next() delivers route poses 0..size-1 (the last with an empty future).
    return std::min<std::int64_t>(cfg_.frames, static_cast<std::int64_t>(route_.poses.size()));
  }

 private:
  static constexpr double kScanPeriodS = 0.1;

  Status loadConfig(const orfield::plugin::PluginContext& context) {
    if (!params_.config.empty()) {
      std::filesystem::path file = params_.config;
      if (file.is_relative() && !context.config_dir.empty()) file = context.config_dir / file;
      auto cfg = sim::loadSimConfig(file);
      if (!cfg) return cfg.status().withContext("sim driver");
      cfg_ = *cfg;
    }
    if (params_.seed >= 0) cfg_.seed = static_cast<std::uint64_t>(params_.seed);
    if (params_.frames > 0) cfg_.frames = params_.frames;
    return Status::ok();
  }

  // The noisy OSM route of the driven legs, in the output frame, every 0.5 m.
  Status makeGuidance() {
    const auto truth = town_->toRoadGraph(cfg_.anchor_lat_deg, cfg_.anchor_lon_deg);
    auto noisy = sim::applyOsmNoise(truth, route_.legs, cfg_.osm_noise, cfg_.seed);
    if (!noisy) return noisy.status().withContext("sim driver");
    origin_ = params_.map_frame == "town"
                  ? core::Pose3::Identity()
                  : sim::sensorPose(*town_, route_.poses.front(), cfg_.lidar.mount_height_m);
    const core::Pose3 inv = origin_.inverse();
    core::Path local;
    for (const auto& q : noisy->route.points) {
      local.points.push_back(
          (inv * Eigen::Vector3d(q.x(), q.y(), origin_.translation().z())).head<2>());
    }
    guidance_ = std::make_shared<const core::Path>(core::resampleByArcLength(local, 0.5));
    return Status::ok();
  }

  void startClosedLoop() {
    sim::DriveWorld world;
    const sim::Town* town = town_.get();
    world.drivable = [town](const Eigen::Vector2d& p) { return town->drivable(p.x(), p.y()); };
    world.occupied = [town](const Eigen::Vector2d& p) { return town->occupiedAt(p.x(), p.y()); };
    drive_ = std::make_unique<sim::ClosedLoopDrive>(cfg_.vehicle, cfg_.interventions,
                                                    route_.lane_path, std::move(world));
    reference_ = std::make_shared<const core::Path>(toOutputFrame(drive_->reference().path()));
  }

  // Drives the car to the next scan time (the first frame: where it stands).
  core::DriveReport advanceClosedLoop() {
    core::DriveReport report = drive_->advance(frame_ == 0 ? 0.0 : next_scan_s_);
    time_s_ = drive_->timeS();
    next_scan_s_ = time_s_ + kScanPeriodS;  // without a command, the next scan
    state_ = drive_->pose();
    interventions_ += static_cast<int>(report.interventions.size());
    for (const core::Intervention& i : report.interventions) {
      if (logger_)
        logger_->info("sim: intervention {} at {:.1f} s ({}): {}", interventions_, i.stamp_s,
                      i.cause, i.detail);
    }
    const core::Pose2 inv = toPose2Output();
    for (core::Pose2& p : report.driven) p = inv * p;
    for (core::Intervention& i : report.interventions) i.position_m = inv.transform(i.position_m);
    report.reference = reference_;
    return report;
  }

  // What a pose-only read delivers: sequence, index, stamp, pose and route.
  void fillPose(core::Frame* frame) const {
    const core::Pose3 sensor = sim::sensorPose(*town_, state_, cfg_.lidar.mount_height_m);
    frame->sequence = cfg_.sequence;
    frame->index = frame_;
    frame->stamp_s = drive_ ? time_s_ : 0.1 * static_cast<double>(frame_);
    frame->pose = origin_.inverse() * sensor;
    frame->cloud = {};
    frame->route = guidance_;
    frame->ground_truth.reset();
  }

  // The scan and the ground truth of the frame fillPose() filled.
  void fillScans(core::Frame* frame) const {
    const core::Pose3 sensor = sim::sensorPose(*town_, state_, cfg_.lidar.mount_height_m);
    frame->cloud = lidar_->scan(sensor, static_cast<std::uint64_t>(frame_) + cfg_.seed * 100003u);
    if (params_.ground_truth) {
      core::GroundTruth gt;
      gt.future_ego = drive_ ? futureAlongReference() : futureAlongRoute();
      if (params_.full_observation_scans > 0) gt.full_observation = fullObservation(*frame);
      frame->ground_truth = std::move(gt);
    }
  }

  core::Path futureAlongRoute() const {
    core::Path future;
    const core::Pose2 inv = state_.inverse();
    double len = 0.0;
    future.points.push_back({0, 0});
    for (std::size_t k = progress_ + 1; k < route_.poses.size() && len < params_.future_length_m;
         ++k) {
      const Eigen::Vector2d q = inv.transform(route_.poses[k].translation());
      len += (q - future.points.back()).norm();
      future.points.push_back(q);
    }
    return future;
  }

  // Closed loop: the reference ahead of the car's progress, in its ego frame.
  core::Path futureAlongReference() const {
    core::Path future;
    future.points.push_back({0, 0});
    const core::Pose2 inv = state_.inverse();
    const sim::ReferenceTrack& ref = drive_->reference();
    const double s0 = drive_->progressM();
    for (double s = s0 + 0.5; s <= std::min(ref.lengthM(), s0 + params_.future_length_m); s += 0.5)
      future.points.push_back(inv.transform(ref.poseAt(s).translation()));
    return future;
  }

  // The oracles' full observation: scans simulated at the route poses before and after this one
  // (every full_observation_step poses), aggregated into this frame's sensor frame.
  core::PointCloud fullObservation(const core::Frame& current) const {
    std::vector<core::Frame> others;
    const long long n = params_.full_observation_scans, step = params_.full_observation_step;
    const long long last = static_cast<long long>(route_.poses.size()) - 1;
    for (long long k = -n; k <= n; ++k) {
      const long long i = static_cast<long long>(progress_) + k * step;
      if (k == 0 || i < 0 || i > last) continue;
      const core::Pose3 sensor = sim::sensorPose(*town_, route_.poses[static_cast<std::size_t>(i)],
                                                 cfg_.lidar.mount_height_m);
      core::Frame f;
      f.pose = origin_.inverse() * sensor;
      f.cloud = lidar_->scan(sensor, static_cast<std::uint64_t>(i) * 7919u + cfg_.seed);
      others.push_back(std::move(f));
    }
    std::vector<const core::Frame*> ptrs;
    for (const auto& f : others) ptrs.push_back(&f);
    return orfield::observe::aggregateScans(current, ptrs);
  }

  core::Pose2 toPose2Output() const { return core::toPose2(origin_).inverse(); }
  core::Path toOutputFrame(const core::Path& town_path) const {
    const core::Pose2 inv = toPose2Output();
    core::Path out;
    for (const Eigen::Vector2d& p : town_path.points) out.points.push_back(inv.transform(p));
    return out;
  }

  Params params_;
  sim::SimConfig cfg_;
  std::unique_ptr<sim::Town> town_;
  sim::EgoRoute route_;
  std::unique_ptr<sim::LidarSimulator> lidar_;
  std::shared_ptr<const core::Path> guidance_, reference_;
  std::shared_ptr<spdlog::logger> logger_;
  std::unique_ptr<sim::ClosedLoopDrive> drive_;
  core::Pose3 origin_ = core::Pose3::Identity();
  core::Pose2 state_;
  std::size_t progress_ = 0;
  int frame_ = 0;
  int interventions_ = 0;
  double time_s_ = 0.0, next_scan_s_ = 0.0;
};

}  // namespace orfield_sim_driver

ORFIELD_REGISTER_DRIVER(
    orfield_sim_driver::SimDriver, "sim",
    "Procedural town + LiDAR simulator; open loop, or closed loop with a kinematic car, "
    "interventions and tours");
