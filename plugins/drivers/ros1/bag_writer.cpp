// BagWriter (see bag_writer.hpp).
#include "bag_writer.hpp"

#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <rosbag/bag.h>
#include <sensor_msgs/NavSatFix.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2_msgs/TFMessage.h>

#include <cstring>

#include "pose_lookup.hpp"

namespace orfield::ros1 {
namespace {

using sensor_msgs::PointField;

void addField(sensor_msgs::PointCloud2* msg, const std::string& name, std::uint32_t offset,
              std::uint8_t type) {
  PointField f;
  f.name = name;
  f.offset = offset;
  f.datatype = type;
  f.count = 1;
  msg->fields.push_back(f);
}

geometry_msgs::TransformStamped transform(double stamp_s, const std::string& parent,
                                          const std::string& child, const Eigen::Isometry3d& p) {
  geometry_msgs::TransformStamped t;
  t.header.stamp = ros::Time(stamp_s);
  t.header.frame_id = parent;
  t.child_frame_id = child;
  const geometry_msgs::Pose pose = toPoseMsg(p);
  t.transform.translation.x = pose.position.x;
  t.transform.translation.y = pose.position.y;
  t.transform.translation.z = pose.position.z;
  t.transform.rotation = pose.orientation;
  return t;
}

// Velodyne layout (x y z intensity float32, ring uint16, time float32) + label uint32.
constexpr std::uint32_t kPointStep = 28;

sensor_msgs::PointCloud2 velodyneCloud(double stamp_s, const std::string& frame,
                                       const std::vector<float>& xyzi,
                                       const std::vector<std::uint32_t>& labels) {
  sensor_msgs::PointCloud2 msg;
  msg.header.stamp = ros::Time(stamp_s);
  msg.header.frame_id = frame;
  addField(&msg, "x", 0, PointField::FLOAT32);
  addField(&msg, "y", 4, PointField::FLOAT32);
  addField(&msg, "z", 8, PointField::FLOAT32);
  addField(&msg, "intensity", 12, PointField::FLOAT32);
  addField(&msg, "ring", 16, PointField::UINT16);
  addField(&msg, "time", 20, PointField::FLOAT32);
  if (!labels.empty()) addField(&msg, "label", 24, PointField::UINT32);
  const std::size_t n = xyzi.size() / 4;
  msg.height = 1;
  msg.width = static_cast<std::uint32_t>(n);
  msg.point_step = kPointStep;
  msg.row_step = kPointStep * msg.width;
  msg.is_dense = true;
  msg.data.assign(n * kPointStep, 0);
  for (std::size_t i = 0; i < n; ++i) {
    std::uint8_t* p = msg.data.data() + i * kPointStep;
    std::memcpy(p, &xyzi[4 * i], 4 * sizeof(float));
    if (!labels.empty()) std::memcpy(p + 24, &labels[i], sizeof(std::uint32_t));
  }
  return msg;
}

}  // namespace

struct BagWriter::Impl {
  std::string path;
  BagWriterOptions options;
  rosbag::Bag bag;
  bool wrote_static = false;
};

BagWriter::BagWriter() : impl_(std::make_unique<Impl>()) {}
BagWriter::~BagWriter() { (void)close(); }

std::string BagWriter::open(const std::string& path, const BagWriterOptions& options,
                            std::unique_ptr<BagWriter>* out) {
  std::unique_ptr<BagWriter> w(new BagWriter());
  w->impl_->path = path;
  w->impl_->options = options;
  try {
    w->impl_->bag.open(path, rosbag::bagmode::Write);
  } catch (const std::exception& e) {
    return "bag " + path + ": " + e.what();
  }
  *out = std::move(w);
  return {};
}

std::string BagWriter::writeRoute(double stamp_s, const Route& route) {
  nav_msgs::Path msg;
  msg.header.stamp = ros::Time(stamp_s);
  msg.header.frame_id = impl_->options.map_frame;
  for (const Eigen::Vector2d& p : route.points) {
    geometry_msgs::PoseStamped s;
    s.header = msg.header;
    s.pose.position.x = p.x();
    s.pose.position.y = p.y();
    s.pose.orientation.w = 1.0;
    msg.poses.push_back(s);
  }
  try {
    impl_->bag.write(impl_->options.route_topic, msg.header.stamp, msg);
  } catch (const std::exception& e) {
    return "bag " + impl_->path + ": " + e.what();
  }
  return {};
}

std::string BagWriter::writeScan(double stamp_s, const Eigen::Isometry3d& map_to_lidar,
                                 const std::vector<float>& xyzi,
                                 const std::vector<std::uint32_t>& labels) {
  const BagWriterOptions& o = impl_->options;
  const ros::Time t(stamp_s);
  const Eigen::Isometry3d map_to_base = map_to_lidar * o.base_to_lidar.inverse();
  try {
    if (!impl_->wrote_static) {
      tf2_msgs::TFMessage s;
      s.transforms.push_back(transform(stamp_s, o.base_frame, o.lidar_frame, o.base_to_lidar));
      impl_->bag.write("/tf_static", t, s);
      impl_->wrote_static = true;
    }
    tf2_msgs::TFMessage tf;
    tf.transforms.push_back(transform(stamp_s, o.map_frame, o.base_frame, map_to_base));
    impl_->bag.write("/tf", t, tf);
    if (!o.odometry_topic.empty()) {
      nav_msgs::Odometry odom;
      odom.header.stamp = t;
      odom.header.frame_id = o.map_frame;
      odom.child_frame_id = o.base_frame;
      odom.pose.pose = toPoseMsg(map_to_base);
      impl_->bag.write(o.odometry_topic, t, odom);
    }
    impl_->bag.write(o.points_topic, t, velodyneCloud(stamp_s, o.lidar_frame, xyzi, labels));
  } catch (const std::exception& e) {
    return "bag " + impl_->path + ": " + e.what();
  }
  return {};
}

std::string BagWriter::writeFix(const Fix& fix) {
  sensor_msgs::NavSatFix msg;
  msg.header.stamp = ros::Time(fix.stamp_s);
  msg.header.frame_id = impl_->options.base_frame;
  msg.status.status = sensor_msgs::NavSatStatus::STATUS_FIX;
  msg.status.service = sensor_msgs::NavSatStatus::SERVICE_GPS;
  msg.latitude = fix.lat_deg;
  msg.longitude = fix.lon_deg;
  msg.altitude = fix.alt_m;
  msg.position_covariance_type = sensor_msgs::NavSatFix::COVARIANCE_TYPE_UNKNOWN;
  try {
    impl_->bag.write(impl_->options.navsat_topic, msg.header.stamp, msg);
  } catch (const std::exception& e) {
    return "bag " + impl_->path + ": " + e.what();
  }
  return {};
}

std::string BagWriter::close() {
  try {
    if (impl_ && impl_->bag.isOpen()) impl_->bag.close();
  } catch (const std::exception& e) {
    return "bag " + impl_->path + ": " + e.what();
  }
  return {};
}

}  // namespace orfield::ros1
