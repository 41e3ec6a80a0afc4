// ros1: the ROS 1 driver. Live (default): subscribes to a PointCloud2, tf or nav_msgs/Odometry
// and a nav_msgs/Path route on ROS_MASTER_URI, and publishes the planned path, the field arrows,
// the free-space grid and a JSON status (docs/deployment.md). Bag mode (`bag: FILE`): replays a
// rosbag open loop with no master, with the driven future from the bag's poses as ground truth.
#include <memory>
#include <string>

#include "bag_source.hpp"
#include "cycle_messages.hpp"
#include "online_node.hpp"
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
      std::filesystem::path file = params_.route_file;
      if (file.is_relative() && !context.config_dir.empty()) file = context.config_dir / file;
      auto route = io::readGuidance(file);
      if (!route) return route.status().withContext("ros1 route_file");
      file_route_ = std::make_shared<const core::Path>(std::move(*route));
    }
    if (params_.bag.empty()) return Status::ok();  // live: joins the master at the first next()
    std::unique_ptr<BagSource> bag;
    const std::string err = BagSource::open(params_.bag, params_.source, &bag);
    if (!err.empty()) return core::notFound("ros1: " + err);
    bag_ = std::move(bag);
    if (bag_->route()) bag_route_ = toPath(*bag_->route());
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
  std::int64_t consumed_ = 0;
  std::size_t next_ = 0;
  bool has_previous_ = false;
  core::Pose3 previous_pose_ = core::Pose3::Identity();
  core::Pose3 last_pose_ = core::Pose3::Identity();
  Stamp last_stamp_;
  std::string last_frame_id_;
  StatusCounters counters_;
};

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
    frame->route = file_route_ ? file_route_ : bag_route_;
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
  frame->route = file_route_ ? file_route_ : bag_route_;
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
  if (r != WaitResult::kScan) {
    counters_.last_driver_error = "ros1: " + message;
    if (r == WaitResult::kError) ++counters_.rejected;
    return {r == WaitResult::kTimeout ? core::StatusCode::kTimeout : core::StatusCode::kParseError,
            counters_.last_driver_error};
  }
  if (in.route && (!live_route_ || live_route_->points != in.route->points))
    live_route_ = toPath(*in.route);
  frame->route = file_route_ ? file_route_ : live_route_;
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
