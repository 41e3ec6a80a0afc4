// OnlineNode (see online_node.hpp): roscpp, tf2_ros.
#include "online_node.hpp"

#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <sensor_msgs/NavSatFix.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/String.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdlib>
#include <mutex>

#include "cloud_conversion.hpp"
#include "pose_lookup.hpp"

namespace orfield::ros1 {
namespace {

std::string stampText(const Stamp& s) {
  std::string nsec = std::to_string(s.nsec);
  return std::to_string(s.sec) + "." + std::string(9 - std::min<std::size_t>(9, nsec.size()), '0') +
         nsec;
}

// ros::init once per process (a second driver joins with the same node).
std::string initRos(const OnlineOptions& o) {
  if (std::getenv("ROS_MASTER_URI") == nullptr) {
    return "ROS_MASTER_URI is not set: start a master (rosmaster --core) and export "
           "ROS_MASTER_URI, or give `bag: FILE` to replay a bag without one";
  }
  if (!ros::isInitialized()) {
    ros::M_string remappings;
    ros::init(remappings, o.node_name, ros::init_options::NoSigintHandler);
  }
  ros::master::setRetryTimeout(ros::WallDuration(o.master_timeout_s));
  if (!ros::master::check()) {
    return std::string("no ROS master answers at ROS_MASTER_URI = ") +
           std::getenv("ROS_MASTER_URI");
  }
  return {};
}

}  // namespace

struct OnlineNode::Impl {
  OnlineOptions o;
  std::unique_ptr<ros::NodeHandle> nh;
  std::unique_ptr<tf2_ros::Buffer> tf;
  std::unique_ptr<tf2_ros::TransformListener> listener;
  std::unique_ptr<ros::AsyncSpinner> spinner;
  ros::Subscriber points_sub, odom_sub, route_sub, fix_sub;
  ros::Publisher path_pub, markers_pub, grid_pub, status_pub;

  std::mutex mutex;
  std::condition_variable arrived;
  sensor_msgs::PointCloud2ConstPtr newest;
  std::int64_t received = 0, consumed = 0;
  std::vector<StampedPose> odometry;  // newest last, bounded
  std::string odometry_child;
  std::optional<Route> route;
  std::vector<Fix> fixes;  // since the last next(), bounded

  void onPoints(const sensor_msgs::PointCloud2ConstPtr& msg) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      newest = msg;
      ++received;
    }
    arrived.notify_all();
  }
  void onOdometry(const nav_msgs::OdometryConstPtr& msg) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      odometry.push_back({msg->header.stamp.toSec(), toEigen(msg->pose.pose)});
      odometry_child = msg->child_frame_id;
      if (odometry.size() > 400) odometry.erase(odometry.begin(), odometry.begin() + 200);
    }
    arrived.notify_all();
  }
  void onRoute(const nav_msgs::PathConstPtr& msg) {
    Route r;
    r.frame_id = msg->header.frame_id;
    for (const auto& s : msg->poses) r.points.emplace_back(s.pose.position.x, s.pose.position.y);
    std::lock_guard<std::mutex> lock(mutex);
    route = std::move(r);
  }

  void onFix(const sensor_msgs::NavSatFixConstPtr& msg) {
    if (msg->status.status < sensor_msgs::NavSatStatus::STATUS_FIX) return;
    if (!std::isfinite(msg->latitude) || !std::isfinite(msg->longitude)) return;
    const double alt = std::isfinite(msg->altitude) ? msg->altitude : 0.0;
    std::lock_guard<std::mutex> lock(mutex);
    fixes.push_back({msg->header.stamp.toSec(), msg->latitude, msg->longitude, alt});
    if (fixes.size() > 2000) fixes.erase(fixes.begin(), fixes.begin() + 1000);
  }

  void start() {
    const SourceOptions& s = o.source;
    nh = std::make_unique<ros::NodeHandle>();
    tf = std::make_unique<tf2_ros::Buffer>(ros::Duration(30.0));
    listener = std::make_unique<tf2_ros::TransformListener>(*tf, *nh);
    points_sub = nh->subscribe(s.points_topic, static_cast<std::uint32_t>(o.points_queue),
                               &Impl::onPoints, this, ros::TransportHints().tcpNoDelay());
    if (!s.odometry_topic.empty()) {
      odom_sub = nh->subscribe(s.odometry_topic, static_cast<std::uint32_t>(o.odometry_queue),
                               &Impl::onOdometry, this);
    }
    if (!s.route_topic.empty()) route_sub = nh->subscribe(s.route_topic, 1, &Impl::onRoute, this);
    if (!s.navsat_topic.empty()) fix_sub = nh->subscribe(s.navsat_topic, 100, &Impl::onFix, this);
    const auto q = static_cast<std::uint32_t>(o.publish_queue);
    path_pub = nh->advertise<nav_msgs::Path>(o.path_topic, q);
    markers_pub = nh->advertise<visualization_msgs::MarkerArray>(o.markers_topic, q);
    grid_pub = nh->advertise<nav_msgs::OccupancyGrid>(o.grid_topic, q);
    status_pub = nh->advertise<std_msgs::String>(o.status_topic, q);
    spinner = std::make_unique<ros::AsyncSpinner>(2);
    spinner->start();
  }

  std::string pose(const Scan& scan, Eigen::Isometry3d* out) {
    const SourceOptions& s = o.source;
    const std::string lidar = s.lidar_frame.empty() ? scan.frame_id : s.lidar_frame;
    const ros::Time t(scan.stamp.sec, scan.stamp.nsec);
    if (s.odometry_topic.empty()) {
      std::string why;
      if (!tf->canTransform(s.map_frame, lidar, t, ros::Duration(o.pose_timeout_s), &why))
        return "no pose " + s.map_frame + " <- " + lidar + " for the scan stamped " +
               stampText(scan.stamp) + ": " + why;
      return lookupTf(*tf, s.map_frame, lidar, t, out);
    }
    std::unique_lock<std::mutex> lock(mutex);
    const auto fresh = [&] { return !odometry.empty() && odometry.back().stamp_s >= scan.stamp_s; };
    arrived.wait_for(lock, std::chrono::duration<double>(o.pose_timeout_s), fresh);
    std::string err = interpolatePose(odometry, scan.stamp_s, s.pose_tolerance_s, out);
    const std::string child = odometry_child;
    lock.unlock();
    if (!err.empty()) {
      return s.odometry_topic + " for the scan stamped " + stampText(scan.stamp) + ": " + err;
    }
    Eigen::Isometry3d base_lidar;
    err = lookupTf(*tf, child, lidar, ros::Time(0), &base_lidar);
    if (!err.empty()) return err;
    *out = *out * base_lidar;
    return {};
  }
};

OnlineNode::OnlineNode() : impl_(std::make_unique<Impl>()) {}

OnlineNode::~OnlineNode() {
  // Publishing is asynchronous: give the last messages (serve's final stop) time to leave
  // before the node handle goes (the last one shuts roscpp down).
  ros::WallDuration(0.2).sleep();
  if (impl_->spinner) impl_->spinner->stop();
}

std::string OnlineNode::create(const OnlineOptions& options, std::unique_ptr<OnlineNode>* out) {
  try {
    const std::string err = initRos(options);
    if (!err.empty()) return err;
    std::unique_ptr<OnlineNode> node(new OnlineNode());
    node->impl_->o = options;
    node->impl_->start();
    *out = std::move(node);
  } catch (const std::exception& e) {
    return std::string("joining the ROS master: ") + e.what();
  }
  return {};
}

WaitResult OnlineNode::next(LiveScan* out, std::string* message) {
  Impl& m = *impl_;
  sensor_msgs::PointCloud2ConstPtr msg;
  {
    std::unique_lock<std::mutex> lock(m.mutex);
    const bool got = m.arrived.wait_for(lock, std::chrono::duration<double>(m.o.message_timeout_s),
                                        [&] { return m.received > m.consumed; });
    if (!got) {
      *message = "no scan for " + std::to_string(m.o.message_timeout_s) + " s on " +
                 m.o.source.points_topic;
      return WaitResult::kTimeout;
    }
    msg = m.newest;
    m.consumed = m.received;
    out->received = m.received;
    out->route = m.route;
    out->fixes.swap(m.fixes);
    m.fixes.clear();
  }
  const std::string err =
      convertCloud(*msg, m.o.source.fields, m.o.source.points_topic, &out->scan);
  if (!err.empty()) {
    *message = err;
    return WaitResult::kError;
  }
  const std::string perr = m.pose(out->scan, &out->pose);
  if (!perr.empty()) {
    *message = perr;
    return WaitResult::kTimeout;
  }
  return WaitResult::kScan;
}

std::string OnlineNode::publishPath(const Stamp& stamp, const std::string& frame,
                                    const std::vector<Eigen::Vector3d>& poses) {
  nav_msgs::Path msg;
  msg.header.stamp = ros::Time(stamp.sec, stamp.nsec);
  msg.header.frame_id = frame;
  for (const Eigen::Vector3d& p : poses) {
    geometry_msgs::PoseStamped s;
    s.header = msg.header;
    s.pose.position.x = p.x();
    s.pose.position.y = p.y();
    s.pose.orientation.z = std::sin(p.z() / 2.0);
    s.pose.orientation.w = std::cos(p.z() / 2.0);
    msg.poses.push_back(s);
  }
  impl_->path_pub.publish(msg);
  return {};
}

std::string OnlineNode::publishMarkers(const Stamp& stamp, const std::string& frame,
                                       const std::vector<Arrow>& arrows, double length_m) {
  visualization_msgs::MarkerArray array;
  visualization_msgs::Marker clear;
  clear.action = visualization_msgs::Marker::DELETEALL;
  array.markers.push_back(clear);
  int id = 0;
  for (const Arrow& a : arrows) {
    visualization_msgs::Marker m;
    m.header.stamp = ros::Time(stamp.sec, stamp.nsec);
    m.header.frame_id = frame;
    m.ns = "orfield";
    m.id = id++;
    m.type = visualization_msgs::Marker::ARROW;
    m.action = visualization_msgs::Marker::ADD;
    geometry_msgs::Point tail, head;
    tail.x = a.tail.x();
    tail.y = a.tail.y();
    head.x = a.tail.x() + a.direction.x() * length_m * a.strength;
    head.y = a.tail.y() + a.direction.y() * length_m * a.strength;
    m.points = {tail, head};
    m.pose.orientation.w = 1.0;
    m.scale.x = 0.05;
    m.scale.y = 0.1;
    m.scale.z = 0.1;
    m.color.a = 1.0f;
    m.color.r = static_cast<float>(1.0 - a.strength);
    m.color.g = static_cast<float>(a.strength);
    array.markers.push_back(m);
  }
  impl_->markers_pub.publish(array);
  return {};
}

std::string OnlineNode::publishGrid(const Stamp& stamp, const std::string& frame,
                                    const GridMsg& grid) {
  nav_msgs::OccupancyGrid msg;
  msg.header.stamp = ros::Time(stamp.sec, stamp.nsec);
  msg.header.frame_id = frame;
  msg.info.map_load_time = msg.header.stamp;
  msg.info.resolution = static_cast<float>(grid.resolution_m);
  msg.info.width = static_cast<std::uint32_t>(grid.width);
  msg.info.height = static_cast<std::uint32_t>(grid.height);
  msg.info.origin = toPoseMsg(grid.origin);
  msg.data = grid.data;
  impl_->grid_pub.publish(msg);
  return {};
}

std::string OnlineNode::publishStatus(const std::string& json) {
  std_msgs::String msg;
  msg.data = json;
  impl_->status_pub.publish(msg);
  return {};
}

}  // namespace orfield::ros1
