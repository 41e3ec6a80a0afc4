// BagSource (see bag_source.hpp): rosbag C++ API, tf2::BufferCore for the poses.
#include "bag_source.hpp"

#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/NavSatFix.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2_msgs/TFMessage.h>

#include <algorithm>
#include <cmath>

#include "cloud_conversion.hpp"
#include "pose_lookup.hpp"

namespace orfield::ros1 {

struct BagSource::Impl {
  std::string path;
  SourceOptions options;
  rosbag::Bag bag;
  tf2::BufferCore tf{ros::Duration(1.0e7)};
  std::vector<StampedPose> odometry;
  std::string odometry_child;
  std::vector<double> stamps;
  std::vector<ros::Time> times;  // the same, exactly
  std::vector<std::string> frames;
  std::optional<Route> route;
  std::vector<Fix> fixes;
  std::unique_ptr<rosbag::View> view;
  rosbag::View::iterator it;
  std::size_t position = 0;

  std::string where() const { return "bag " + path; }

  void addTf(const tf2_msgs::TFMessage& msg, bool is_static) {
    for (const auto& t : msg.transforms) tf.setTransform(t, "bag", is_static);
  }

  // A fix without a position (STATUS_NO_FIX, NaN) is skipped.
  void addFix(const sensor_msgs::NavSatFix& f) {
    if (f.status.status < sensor_msgs::NavSatStatus::STATUS_FIX) return;
    if (!std::isfinite(f.latitude) || !std::isfinite(f.longitude)) return;
    const double alt = std::isfinite(f.altitude) ? f.altitude : 0.0;
    fixes.push_back({f.header.stamp.toSec(), f.latitude, f.longitude, alt});
  }

  // tf, odometry, route and GPS fixes, in one pass.
  std::string readContext() {
    std::vector<std::string> topics = {"/tf", "/tf_static"};
    if (!options.odometry_topic.empty()) topics.push_back(options.odometry_topic);
    if (!options.route_topic.empty()) topics.push_back(options.route_topic);
    if (!options.navsat_topic.empty()) topics.push_back(options.navsat_topic);
    rosbag::View v(bag, rosbag::TopicQuery(topics));
    for (const rosbag::MessageInstance& m : v) {
      if (auto t = m.instantiate<tf2_msgs::TFMessage>()) {
        addTf(*t, m.getTopic() == "/tf_static");
      } else if (auto o = m.instantiate<nav_msgs::Odometry>()) {
        odometry.push_back({o->header.stamp.toSec(), toEigen(o->pose.pose)});
        odometry_child = o->child_frame_id;
      } else if (auto p = m.instantiate<nav_msgs::Path>()) {
        Route r;
        r.frame_id = p->header.frame_id;
        for (const auto& s : p->poses) r.points.emplace_back(s.pose.position.x, s.pose.position.y);
        route = std::move(r);
      } else if (auto f = m.instantiate<sensor_msgs::NavSatFix>()) {
        addFix(*f);
      }
    }
    std::sort(odometry.begin(), odometry.end(),
              [](const StampedPose& a, const StampedPose& b) { return a.stamp_s < b.stamp_s; });
    std::sort(fixes.begin(), fixes.end(),
              [](const Fix& a, const Fix& b) { return a.stamp_s < b.stamp_s; });
    if (route && !route->frame_id.empty() && route->frame_id != options.map_frame) {
      return where() + ": the route on " + options.route_topic + " is in frame '" +
             route->frame_id + "', not map_frame '" + options.map_frame + "'";
    }
    return {};
  }

  std::string readStamps() {
    rosbag::View v(bag, rosbag::TopicQuery(options.points_topic));
    for (const rosbag::MessageInstance& m : v) {
      auto c = m.instantiate<sensor_msgs::PointCloud2>();
      if (!c) {
        return where() + ": topic " + options.points_topic + " holds " + m.getDataType() +
               ", not sensor_msgs/PointCloud2";
      }
      stamps.push_back(c->header.stamp.toSec());
      times.push_back(c->header.stamp);
      frames.push_back(options.lidar_frame.empty() ? c->header.frame_id : options.lidar_frame);
    }
    if (stamps.empty()) return where() + ": no message on " + options.points_topic;
    return {};
  }

  void restart() {
    view = std::make_unique<rosbag::View>(bag, rosbag::TopicQuery(options.points_topic));
    it = view->begin();
    position = 0;
  }
};

BagSource::BagSource() : impl_(std::make_unique<Impl>()) {}
BagSource::~BagSource() = default;

std::string BagSource::open(const std::string& path, const SourceOptions& options,
                            std::unique_ptr<BagSource>* out) {
  std::unique_ptr<BagSource> s(new BagSource());
  s->impl_->path = path;
  s->impl_->options = options;
  try {
    s->impl_->bag.open(path, rosbag::bagmode::Read);
    std::string err = s->impl_->readContext();
    if (err.empty()) err = s->impl_->readStamps();
    if (!err.empty()) return err;
    s->impl_->restart();
  } catch (const std::exception& e) {
    return "bag " + path + ": " + e.what();
  }
  *out = std::move(s);
  return {};
}

std::size_t BagSource::size() const { return impl_->stamps.size(); }
const std::vector<double>& BagSource::stamps() const { return impl_->stamps; }
const std::optional<Route>& BagSource::route() const { return impl_->route; }
const std::vector<Fix>& BagSource::fixes() const { return impl_->fixes; }

std::optional<Eigen::Isometry3d> BagSource::pose(std::size_t i, std::string* error) const {
  const Impl& m = *impl_;
  const double t = m.stamps.at(i);
  Eigen::Isometry3d pose;
  std::string err;
  if (m.options.odometry_topic.empty()) {
    err = lookupTf(m.tf, m.options.map_frame, m.frames.at(i), m.times.at(i), &pose);
  } else {
    Eigen::Isometry3d base_lidar;
    err = interpolatePose(m.odometry, t, m.options.pose_tolerance_s, &pose);
    if (err.empty() && !m.odometry_child.empty())
      err = lookupTf(m.tf, m.odometry_child, m.frames.at(i), ros::Time(0), &base_lidar);
    if (err.empty() && !m.odometry_child.empty()) pose = pose * base_lidar;
  }
  if (!err.empty()) {
    *error = m.where() + " scan " + std::to_string(i) + ": " + err;
    return std::nullopt;
  }
  return pose;
}

std::string BagSource::read(std::size_t i, Scan* scan) {
  Impl& m = *impl_;
  try {
    if (i < m.position) m.restart();
    while (m.position < i && m.it != m.view->end()) {
      ++m.it;
      ++m.position;
    }
    if (m.it == m.view->end()) return m.where() + ": scan " + std::to_string(i) + " past the end";
    auto c = m.it->instantiate<sensor_msgs::PointCloud2>();
    ++m.it;
    ++m.position;
    if (!c) return m.where() + ": scan " + std::to_string(i) + " is not a PointCloud2";
    const std::string err = convertCloud(*c, m.options.fields, m.options.points_topic, scan);
    if (!err.empty()) return m.where() + " scan " + std::to_string(i) + ": " + err;
    if (!m.options.lidar_frame.empty()) scan->frame_id = m.options.lidar_frame;
    return {};
  } catch (const std::exception& e) {
    return m.where() + ": scan " + std::to_string(i) + ": " + e.what();
  }
}

}  // namespace orfield::ros1
