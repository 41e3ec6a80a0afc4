// ros1: the ROS 1 driver. Live (default): subscribes to a PointCloud2, tf or nav_msgs/Odometry
// and a nav_msgs/Path route (or a route file, or GPS fixes + an OSM route registered to the
// poses: gps_route.hpp) on ROS_MASTER_URI, and publishes the planned path, the field arrows,
// the free-space grid and a JSON status (docs/deployment.md). Bag mode (`bag: FILE`): replays a
// rosbag open loop with no master, with the driven future from the bag's poses as ground truth.
#include <memory>
#include <string>

#include "bag_source.hpp"
#include "cycle_messages.hpp"
#include "gps_route.hpp"
#include "online_node.hpp"
#include "orfield/io/gps_csv.hpp"
#include "orfield/io/kitti_sequence.hpp"
#include "orfield/plugin/frame_access.hpp"
#include "orfield/plugin/register.hpp"
#include "ros1_params.hpp"

namespace orfield::ros1 {
namespace {

using core::Status;

core::PointCloud toCloud(Scan&& scan) {
  core::PointCloud c;
  c.points.resize(scan.xyzi.size() / 4);
  for (std::size_t i = 0; i < c.points.size(); ++i) {
    c.points[i] = {scan.xyzi[4 * i], scan.xyzi[4 * i + 1], scan.xyzi[4 * i + 2],
                   scan.xyzi[4 * i + 3]};
  }
  c.labels = std::move(scan.labels);
  return c;
}

std::filesystem::path resolve(const std::string& name, const plugin::PluginContext& context) {
  std::filesystem::path file = name;
  if (file.is_relative() && !context.config_dir.empty()) file = context.config_dir / file;
  return file;
}

// The OSM route as lat/lon in driving order: a route CSV (`orfield osm register --route`).
core::Expected<std::vector<io::GpsSample>> readOsmRoute(const std::filesystem::path& file) {
  const std::string name = file.filename().string();
  for (const char* ext : {".osm", ".osm.gz", ".osm.bz2", ".osm.pbf", ".pbf"}) {
    const std::string e = ext;
    if (name.size() > e.size() && name.compare(name.size() - e.size(), e.size(), e) == 0) {
      return core::invalidArgument(
          "ros1: osm_route_file = " + file.string() +
          " is an OSM map, which holds roads but no route: give the route as a route CSV "
          "(time_s,lat_deg,lon_deg,... in driving order, as `orfield osm register --route`)");
    }
  }
  auto route = io::readGpsCsv(file);
  if (!route) return route.status().withContext("ros1 osm_route_file");
  return route;
}

std::shared_ptr<const core::Path> toPath(const Route& route) {
  auto p = std::make_shared<core::Path>();
  p->points = route.points;
  return p;
}

}  // namespace

class Ros1Driver : public plugin::Driver {
 public:
  Status configure(const plugin::PluginContext& context) override {
    logger_ = context.logger;
    ORFIELD_RETURN_IF_ERROR(readParams(context.params, &params_));
    ORFIELD_RETURN_IF_ERROR(params_.validate());
    if (!params_.route_file.empty()) {
      auto route = io::readGuidance(resolve(params_.route_file, context));
      if (!route) return route.status().withContext("ros1 route_file");
      file_route_ = std::make_shared<const core::Path>(std::move(*route));
    }
    if (params_.gpsRoute()) ORFIELD_RETURN_IF_ERROR(configureGpsRoute(context));
    if (params_.bag.empty()) return Status::ok();  // live: joins the master at the first next()
    std::unique_ptr<BagSource> bag;
    const std::string err = BagSource::open(params_.bag, params_.source, &bag);
    if (!err.empty()) return core::notFound("ros1: " + err);
    bag_ = std::move(bag);
    if (bag_->route()) bag_route_ = toPath(*bag_->route());
    if (gps_ && !params_.source.navsat_topic.empty()) {
      if (bag_->fixes().empty()) {
        return core::notFound("ros1: bag " + params_.bag + ": no GPS fix on navsat_topic " +
                              params_.source.navsat_topic);
      }
      timed_fixes_ = bag_->fixes();
    }
    return Status::ok();
  }

  Status next(core::Frame* frame) override {
    if (frame == nullptr) return core::invalidArgument("ros1: frame must not be null");
    return bag_ ? nextFromBag(frame) : nextLive(frame);
  }

  Status command(const core::Trajectory& planned) override {
    if (!live_) {
      return bag_ ? Status{core::StatusCode::kUnimplemented, "ros1: a bag replay is open loop"}
                  : core::failedPrecondition("ros1: command() before the first frame");
    }
    const core::Pose2 to_out = outputPose();
    const std::string err =
        live_->publishPath(last_stamp_, outputFrame(), pathPoses(planned, to_out));
    return err.empty() ? Status::ok() : core::internalError("ros1: " + err);
  }

  Status publish(const plugin::CycleReport& report) override {
    if (!live_) return Status::ok();
    const core::Pose2 to_out = outputPose();
    const std::string frame = outputFrame();
    if (report.field != nullptr && !report.field->empty()) {
      (void)live_->publishMarkers(
          last_stamp_, frame,
          fieldArrows(*report.field, to_out, params_.marker_stride, params_.marker_min_strength),
          params_.marker_stride * report.field->geometry().resolution_m);
    }
    if (report.observation != nullptr && report.observation->free_space) {
      (void)live_->publishGrid(last_stamp_, frame,
                               freeSpaceGrid(*report.observation->free_space, to_out));
    }
    (void)live_->publishStatus(statusJson(report, counters_));
    return Status::ok();
  }

  std::int64_t frameCount() const override {
    if (!bag_) return -1;
    const auto n = static_cast<std::int64_t>(bag_->size());
    return params_.max_frames >= 0 ? std::min<std::int64_t>(n, params_.max_frames) : n;
  }

  Status seek(std::int64_t index) override {
    if (!bag_) return {core::StatusCode::kUnimplemented, "ros1: a live driver cannot seek"};
    if (index < 0) {
      return core::invalidArgument("ros1: seek(" + std::to_string(index) +
                                   ") must be >= 0 (a position past the end gives kEndOfData)");
    }
    next_ = static_cast<std::size_t>(index);
    has_previous_ = false;
    return Status::ok();
  }

 private:
  Status configureGpsRoute(const plugin::PluginContext& context);
  Status gpsRouteAt(double stamp_s, const core::Pose3& pose, core::StatusCode waiting);
  std::shared_ptr<const core::Path> currentRoute() const {
    if (gps_) return gps_->route();
    return file_route_ ? file_route_ : bag_route_;
  }
  Status nextFromBag(core::Frame* frame);
  Status nextLive(core::Frame* frame);
  Status checkJump(const core::Pose3& pose, std::int64_t index);
  void fillGroundTruth(std::size_t i, core::Frame* frame) const;
  core::Pose2 outputPose() const {
    return params_.output_frame == "map" ? core::toPose2(last_pose_) : core::Pose2{};
  }
  std::string outputFrame() const {
    return params_.output_frame == "map" ? params_.source.map_frame : last_frame_id_;
  }

  Params params_;
  std::shared_ptr<spdlog::logger> logger_;
  std::unique_ptr<BagSource> bag_;
  std::unique_ptr<OnlineNode> live_;
  std::shared_ptr<const core::Path> bag_route_, file_route_, live_route_;
  std::unique_ptr<GpsRoute> gps_;
  std::vector<Fix> timed_fixes_;  // gps_file, or the bag's fixes: fed up to each scan's stamp
  std::size_t fix_cursor_ = 0;
  std::int64_t consumed_ = 0;
  std::size_t next_ = 0;
  bool has_previous_ = false;
  core::Pose3 previous_pose_ = core::Pose3::Identity();
  core::Pose3 last_pose_ = core::Pose3::Identity();
  Stamp last_stamp_;
  std::string last_frame_id_;
  StatusCounters counters_;
};

Status Ros1Driver::configureGpsRoute(const plugin::PluginContext& context) {
  auto route = readOsmRoute(resolve(params_.osm_route_file, context));
  if (!route) return route.status();
  if (route->size() < 2) {
    return core::invalidArgument("ros1: osm_route_file = " + params_.osm_route_file + " has " +
                                 std::to_string(route->size()) + " point(s), a route needs 2");
  }
  if (!params_.gps_file.empty()) {
    auto track = io::readGpsCsv(resolve(params_.gps_file, context));
    if (!track) return track.status().withContext("ros1 gps_file");
    for (const io::GpsSample& s : *track)
      timed_fixes_.push_back({s.time_s, s.lat_deg, s.lon_deg, s.alt_m});
  }
  GpsRouteOptions o;
  o.min_fixes = params_.registration_min_fixes;
  o.min_travel_m = params_.registration_min_travel_m;
  o.min_turn_deg = params_.registration_min_turn_deg;
  o.every_fixes = params_.registration_every_fixes;
  gps_ = std::make_unique<GpsRoute>(std::move(*route), o);
  counters_.gps_route = true;
  return Status::ok();
}

// Feeds the fixes up to `stamp_s` and the scan's pose, and registers when due. `waiting` is the
// code while there is no route yet.
Status Ros1Driver::gpsRouteAt(double stamp_s, const core::Pose3& pose, core::StatusCode waiting) {
  for (; fix_cursor_ < timed_fixes_.size() && timed_fixes_[fix_cursor_].stamp_s <= stamp_s;
       ++fix_cursor_) {
    gps_->addFix(timed_fixes_[fix_cursor_]);
  }
  gps_->addPose(stamp_s, pose);
  const Status st = gps_->update();
  counters_.gps_fixes = static_cast<std::int64_t>(gps_->fixCount());
  counters_.gps_travel_m = gps_->travelM();
  counters_.route_residual_m = gps_->route() ? gps_->medianResidualM() : -1.0;
  counters_.route_registration_error = gps_->lastError();
  if (st.isOk()) return st;
  counters_.last_driver_error = "ros1: " + st.message();
  return {waiting, counters_.last_driver_error};
}

Status Ros1Driver::checkJump(const core::Pose3& pose, std::int64_t index) {
  const bool had = has_previous_;
  const double moved = (pose.translation() - previous_pose_.translation()).head<2>().norm();
  previous_pose_ = pose;
  has_previous_ = true;
  if (!had || params_.pose_jump_m <= 0.0 || moved <= params_.pose_jump_m) return Status::ok();
  ++counters_.rejected;
  counters_.last_driver_error =
      "ros1: the pose jumped " + std::to_string(moved) +
      " m between scans (pose_jump_m = " + std::to_string(params_.pose_jump_m) + ") at scan " +
      std::to_string(index) + "; the scan is rejected";
  return core::failedPrecondition(counters_.last_driver_error);
}

void Ros1Driver::fillGroundTruth(std::size_t i, core::Frame* frame) const {
  core::GroundTruth gt;
  const core::Pose3 inv = frame->pose.inverse();
  double length = 0.0;
  Eigen::Vector2d last(0, 0);
  gt.future_ego.points.push_back(last);
  std::string ignored;
  for (std::size_t k = i + 1; k < bag_->size() && length < params_.future_length_m; ++k) {
    const auto pose = bag_->pose(k, &ignored);
    if (!pose) continue;
    const Eigen::Vector2d p = (inv * pose->translation()).head<2>();
    const double step = (p - last).norm();
    if (step < 1e-3) continue;
    length += step;
    gt.future_ego.points.push_back(p);
    last = p;
  }
  frame->ground_truth = std::move(gt);
}

Status Ros1Driver::nextFromBag(core::Frame* frame) {
  if (static_cast<std::int64_t>(next_) >= frameCount())
    return {core::StatusCode::kEndOfData, "ros1: end of bag " + params_.bag};
  const std::size_t i = next_++;
  std::string err;
  const auto pose = bag_->pose(i, &err);
  if (!pose) return core::notFound("ros1: " + err);
  if (plugin::isPoseOnlyRequest(*frame)) {  // plugin/frame_access.hpp: no scan, no ground truth
    *frame = core::Frame{};
    frame->sequence = params_.sequence;
    frame->index = static_cast<std::int64_t>(i);
    frame->stamp_s = bag_->stamps()[i];
    frame->pose = *pose;
    if (gps_)
      ORFIELD_RETURN_IF_ERROR(
          gpsRouteAt(frame->stamp_s, *pose, core::StatusCode::kFailedPrecondition));
    frame->route = currentRoute();
    return checkJump(frame->pose, frame->index);
  }
  Scan scan;
  err = bag_->read(i, &scan);
  if (!err.empty()) return core::parseError("ros1: " + err);
  counters_.dropped_nonfinite += static_cast<std::int64_t>(scan.dropped_nonfinite);
  frame->sequence = params_.sequence;
  frame->index = static_cast<std::int64_t>(i);
  frame->stamp_s = scan.stamp_s;
  frame->pose = *pose;
  if (gps_)
    ORFIELD_RETURN_IF_ERROR(gpsRouteAt(scan.stamp_s, *pose, core::StatusCode::kFailedPrecondition));
  frame->route = currentRoute();
  frame->cloud = toCloud(std::move(scan));
  frame->ground_truth.reset();
  frame->drive.reset();
  if (params_.ground_truth) fillGroundTruth(i, frame);
  return checkJump(frame->pose, frame->index);
}

Status Ros1Driver::nextLive(core::Frame* frame) {
  if (!live_) {
    const std::string err = OnlineNode::create(params_.online(), &live_);
    if (!err.empty()) return core::failedPrecondition("ros1: " + err);
  }
  LiveScan in;
  std::string message;
  const WaitResult r = live_->next(&in, &message);
  if (gps_) {  // fixes count even when the scan is unusable
    for (const Fix& f : in.fixes) gps_->addFix(f);
  }
  if (r != WaitResult::kScan) {
    counters_.last_driver_error = "ros1: " + message;
    if (r == WaitResult::kError) ++counters_.rejected;
    return {r == WaitResult::kTimeout ? core::StatusCode::kTimeout : core::StatusCode::kParseError,
            counters_.last_driver_error};
  }
  if (in.route && (!live_route_ || live_route_->points != in.route->points))
    live_route_ = toPath(*in.route);
  if (gps_) {
    ORFIELD_RETURN_IF_ERROR(gpsRouteAt(in.scan.stamp_s, in.pose, core::StatusCode::kTimeout));
  }
  frame->route = gps_ ? gps_->route() : file_route_ ? file_route_ : live_route_;
  if (!frame->route || frame->route->points.size() < 2) {
    return {core::StatusCode::kTimeout,
            "ros1: no route yet (route_topic = " + params_.source.route_topic + ")"};
  }
  ++consumed_;
  counters_.scans_received = in.received;
  counters_.dropped_scans = in.received - consumed_;
  counters_.dropped_nonfinite += static_cast<std::int64_t>(in.scan.dropped_nonfinite);
  frame->sequence = params_.sequence;
  frame->index = in.received - 1;
  frame->stamp_s = in.scan.stamp_s;
  frame->pose = in.pose;
  const Stamp stamp = in.scan.stamp;
  const std::string frame_id = in.scan.frame_id;
  frame->cloud = toCloud(std::move(in.scan));
  frame->ground_truth.reset();
  frame->drive.reset();
  ORFIELD_RETURN_IF_ERROR(checkJump(frame->pose, frame->index));
  // Only an accepted scan moves the frame commands and markers are published in (serve plans and
  // re-sends in the ego frame of its last good frame).
  last_pose_ = frame->pose;
  last_stamp_ = stamp;
  last_frame_id_ = frame_id;
  return Status::ok();
}

}  // namespace orfield::ros1

ORFIELD_REGISTER_DRIVER(orfield::ros1::Ros1Driver, "ros1",
                        "ROS 1 vehicle: PointCloud2, tf or odometry, route in; path, field "
                        "markers, free space, status out; or a rosbag replay");
