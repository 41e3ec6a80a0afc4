// orfield_ros1_test_node: the vehicle side of the rosmaster integration test
// (ros1_online_test.sh). Replays the scans, tf and route of a bag written by orfield-bag as a
// live vehicle would (stamps = now, 10 Hz), listens to what `orfield serve` with the ros1 driver
// publishes, and checks one phase:
//   normal     every scan gets a path back; paths are in the map frame and start at the ego;
//              field markers and status arrive. Writes the latency report (--report).
//   faults     the scans stop (a stop = empty path after the timeout); a PointCloud2 without z,
//              one with a wrong point_step, one with NaN points (a path, NaN counted); a pose
//              jump; each named in the status.
//   slow       the planner misses its deadline: the watchdog re-sends / stops (late status,
//              empty path with a stop reason).
// Every wait is bounded; prints PASS/FAIL lines and exits 0 when every check passed.
// C++17 (ROS 1 headers).
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/String.h>
#include <tf2_msgs/TFMessage.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

struct BagData {
  std::vector<sensor_msgs::PointCloud2> clouds;
  std::vector<geometry_msgs::TransformStamped> poses;  // map -> base_link, one per cloud
  tf2_msgs::TFMessage static_tf;
  nav_msgs::Path route;
};

bool loadBag(const std::string& path, BagData* out) {
  rosbag::Bag bag;
  bag.open(path, rosbag::bagmode::Read);
  for (const rosbag::MessageInstance& m : rosbag::View(bag)) {
    if (auto c = m.instantiate<sensor_msgs::PointCloud2>()) out->clouds.push_back(*c);
    if (auto t = m.instantiate<tf2_msgs::TFMessage>()) {
      if (m.getTopic() == "/tf_static")
        out->static_tf = *t;
      else if (!t->transforms.empty())
        out->poses.push_back(t->transforms.front());
    }
    if (auto p = m.instantiate<nav_msgs::Path>()) out->route = *p;
  }
  return !out->clouds.empty() && out->clouds.size() == out->poses.size();
}

struct PathMsg {
  ros::Time stamp;
  double received_s = 0.0;  // wall time since start
  std::string frame;
  std::size_t poses = 0;
  double x = 0.0, y = 0.0;  // first pose
};

class Vehicle {
 public:
  explicit Vehicle(BagData data) : data_(std::move(data)), t0_(Clock::now()) {
    points_ = nh_.advertise<sensor_msgs::PointCloud2>("/points", 2);
    tf_ = nh_.advertise<tf2_msgs::TFMessage>("/tf", 10);
    tf_static_ = nh_.advertise<tf2_msgs::TFMessage>("/tf_static", 1, true);
    route_ = nh_.advertise<nav_msgs::Path>("/route", 1, true);
    path_sub_ = nh_.subscribe("/orfield/path", 50, &Vehicle::onPath, this);
    markers_sub_ = nh_.subscribe("/orfield/field_markers", 5, &Vehicle::onMarkers, this);
    status_sub_ = nh_.subscribe("/orfield/status", 50, &Vehicle::onStatus, this);
  }

  double now() const { return std::chrono::duration<double>(Clock::now() - t0_).count(); }

  // Waits (bounded) until serve subscribes to the scans and publishes paths.
  bool waitForServe(double timeout_s) {
    const ros::Time now = ros::Time::now();
    for (auto& t : data_.static_tf.transforms) t.header.stamp = now;
    tf_static_.publish(data_.static_tf);
    data_.route.header.stamp = now;
    route_.publish(data_.route);
    const double until = this->now() + timeout_s;
    while (this->now() < until) {
      if (points_.getNumSubscribers() > 0 && path_sub_.getNumPublishers() > 0) return true;
      ros::WallDuration(0.05).sleep();
    }
    return false;
  }

  // Publishes scan k of the bag stamped now (tf first), optionally altered; returns the stamp.
  ros::Time publishScan(std::size_t k, const std::function<void(sensor_msgs::PointCloud2*)>& edit,
                        double jump_y = 0.0) {
    const ros::Time stamp = ros::Time::now();
    geometry_msgs::TransformStamped pose = data_.poses[k % data_.poses.size()];
    pose.header.stamp = stamp;
    pose.transform.translation.y += jump_y;
    tf2_msgs::TFMessage tf;
    tf.transforms.push_back(pose);
    tf_.publish(tf);
    sensor_msgs::PointCloud2 cloud = data_.clouds[k % data_.clouds.size()];
    cloud.header.stamp = stamp;
    if (edit) edit(&cloud);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      sent_[stamp.toNSec()] = {now(), pose.transform.translation.x, pose.transform.translation.y};
    }
    points_.publish(cloud);
    return stamp;
  }

  void publishTfOnly(std::size_t k) {
    geometry_msgs::TransformStamped pose = data_.poses[k % data_.poses.size()];
    pose.header.stamp = ros::Time::now();
    tf2_msgs::TFMessage tf;
    tf.transforms.push_back(pose);
    tf_.publish(tf);
  }

  std::size_t scanCount() const { return data_.clouds.size(); }

  struct Sent {
    double at_s;
    double x, y;
  };
  std::mutex mutex_;
  std::map<std::uint64_t, Sent> sent_;
  std::vector<PathMsg> paths_;
  std::vector<std::string> status_;
  std::size_t markers_ = 0;

 private:
  void onPath(const nav_msgs::PathConstPtr& msg) {
    PathMsg p;
    p.stamp = msg->header.stamp;
    p.received_s = now();
    p.frame = msg->header.frame_id;
    p.poses = msg->poses.size();
    if (!msg->poses.empty()) {
      p.x = msg->poses.front().pose.position.x;
      p.y = msg->poses.front().pose.position.y;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    paths_.push_back(p);
  }
  void onMarkers(const visualization_msgs::MarkerArrayConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (msg->markers.size() > 1) ++markers_;
  }
  void onStatus(const std_msgs::StringConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    status_.push_back(msg->data);
  }

  BagData data_;
  Clock::time_point t0_;
  ros::NodeHandle nh_;
  ros::Publisher points_, tf_, tf_static_, route_;
  ros::Subscriber path_sub_, markers_sub_, status_sub_;
};

int failures = 0;

void check(bool ok, const std::string& what) {
  std::cout << (ok ? "PASS: " : "FAIL: ") << what << std::endl;
  if (!ok) ++failures;
}

// Waits up to timeout_s for pred() (checked under the vehicle's lock).
template <typename Pred>
bool waitFor(Vehicle& v, double timeout_s, Pred pred) {
  const double until = v.now() + timeout_s;
  while (v.now() < until) {
    {
      std::lock_guard<std::mutex> lock(v.mutex_);
      if (pred()) return true;
    }
    ros::WallDuration(0.01).sleep();
  }
  std::lock_guard<std::mutex> lock(v.mutex_);
  return pred();
}

bool statusHas(const Vehicle& v, const std::string& text) {
  return std::any_of(v.status_.begin(), v.status_.end(),
                     [&](const std::string& s) { return s.find(text) != std::string::npos; });
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const std::size_t i = std::min(v.size() - 1, static_cast<std::size_t>(q * (v.size() - 1) + 0.5));
  return v[i];
}

std::string option(int argc, char** argv, const std::string& name, const std::string& fallback) {
  for (int i = 1; i + 1 < argc; ++i)
    if (argv[i] == name) return argv[i + 1];
  return fallback;
}

}  // namespace

namespace {

struct Answer {
  bool any = false, in_map = true, at_ego = false;
  double latency_ms = 0.0;
};

// The first non-empty path of each stamp.
std::vector<Answer> answers(Vehicle& v, const std::vector<ros::Time>& stamps) {
  std::lock_guard<std::mutex> lock(v.mutex_);
  std::vector<Answer> out(stamps.size());
  for (std::size_t i = 0; i < stamps.size(); ++i) {
    const Vehicle::Sent& sent = v.sent_[stamps[i].toNSec()];
    for (const PathMsg& p : v.paths_) {
      if (p.stamp != stamps[i] || p.poses == 0) continue;
      out[i].any = true;
      out[i].in_map = p.frame == "map";
      out[i].at_ego = std::hypot(p.x - sent.x, p.y - sent.y) < 0.5;
      out[i].latency_ms = (p.received_s - sent.at_s) * 1000.0;
      break;
    }
  }
  return out;
}

bool answered(Vehicle& v, const ros::Time& stamp, bool empty) {
  for (const PathMsg& p : v.paths_)
    if (p.stamp == stamp && (p.poses == 0) == empty) return true;
  return false;
}

std::vector<ros::Time> publishScans(Vehicle& v, std::size_t from, int count, double rate) {
  std::vector<ros::Time> stamps;
  ros::WallRate r(rate);
  for (int k = 0; k < count; ++k) {
    stamps.push_back(v.publishScan(from + static_cast<std::size_t>(k), {}));
    r.sleep();
  }
  return stamps;
}

int phaseNormal(Vehicle& v, int scans, double rate, const std::string& report,
                const std::string& label, const std::string& stamps_file) {
  const std::vector<ros::Time> stamps = publishScans(v, 0, scans, rate);
  waitFor(v, 3.0, [&] {
    return std::all_of(stamps.begin(), stamps.end(),
                       [&](const ros::Time& t) { return answered(v, t, false); });
  });
  const std::vector<Answer> a = answers(v, stamps);
  std::vector<double> lat;
  int any = 0, map = 0, ego = 0;
  for (const Answer& x : a) {
    if (!x.any) continue;
    ++any;
    map += x.in_map;
    ego += x.at_ego;
    lat.push_back(x.latency_ms);
  }
  const int n = static_cast<int>(stamps.size());
  // Under load serve keeps only the newest scan and the watchdog stops late cycles: which scans
  // must have a path is checked against serve's own record (ros1_online_test.sh, --stamps).
  std::cout << "INFO: paths came back for " << any << " of " << n << " scans" << std::endl;
  check(any > 0, "paths come back");
  std::ofstream stamps_out(stamps_file);
  for (std::size_t i = 0; i < stamps.size(); ++i) {
    stamps_out << stamps[i].sec << "." << std::setw(9) << std::setfill('0') << stamps[i].nsec << " "
               << (a[i].any ? 1 : 0) << "\n";
  }
  check(map == any, "every path is in the map frame (" + std::to_string(map) + " of " +
                        std::to_string(any) + ")");
  check(ego >= any * 9 / 10 && ego > 0, "paths start at the ego, within 0.5 m (" +
                                            std::to_string(ego) + " of " + std::to_string(any) +
                                            "; re-sent paths of late cycles may not)");
  {
    std::lock_guard<std::mutex> lock(v.mutex_);
    check(v.markers_ > 0, "field markers arrived (" + std::to_string(v.markers_) + " arrays)");
    check(!v.status_.empty(), "status arrived (" + std::to_string(v.status_.size()) + ")");
  }
  std::ofstream out(report, std::ios::app);
  out << "| " << label << " | " << n << " | " << any << " | " << (n - any) << " | "
      << percentile(lat, 0.5) << " | " << percentile(lat, 0.95) << " | "
      << (lat.empty() ? 0.0 : *std::max_element(lat.begin(), lat.end())) << " |\n";
  std::cout << "latency " << label << ": scans " << n << ", paths " << any << ", median "
            << percentile(lat, 0.5) << " ms, p95 " << percentile(lat, 0.95) << " ms\n";
  return 0;
}

void stopPhase(Vehicle& v, std::size_t* k, double rate) {
  publishScans(v, *k, 5, rate);
  *k += 5;
  const double stopped_at = v.now();
  ros::WallRate r(rate);
  for (int i = 0; i < 15; ++i) {  // 1.5 s of tf without scans
    v.publishTfOnly(*k);
    r.sleep();
  }
  const bool stop = waitFor(v, 0.5, [&] {
    return std::any_of(v.paths_.begin(), v.paths_.end(),
                       [&](const PathMsg& p) { return p.poses == 0 && p.received_s > stopped_at; });
  });
  check(stop, "scans stop: an empty path (stop) follows the message timeout");
  check(waitFor(v, 0.5, [&] { return statusHas(v, "no scan for"); }),
        "scans stop: the status names the timeout (\"no scan for ... on /points\")");
}

void malformedPhase(Vehicle& v, std::size_t* k, double rate) {
  ros::WallRate r(rate);
  auto scan = [&](const std::function<void(sensor_msgs::PointCloud2*)>& edit) {
    const ros::Time t = v.publishScan((*k)++, edit);
    r.sleep();
    return t;
  };
  for (int i = 0; i < 3; ++i) scan({});
  scan([](sensor_msgs::PointCloud2* c) {
    c->fields.erase(std::remove_if(c->fields.begin(), c->fields.end(),
                                   [](const sensor_msgs::PointField& f) { return f.name == "z"; }),
                    c->fields.end());
  });
  scan({});
  scan([](sensor_msgs::PointCloud2* c) { c->point_step = 12; });
  scan({});
  std::size_t nan_points = 0;
  const ros::Time nan_stamp = scan([&](sensor_msgs::PointCloud2* c) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (std::size_t i = 0; i < c->width; i += 10, ++nan_points)
      std::memcpy(c->data.data() + i * c->point_step, &nan, sizeof(float));
  });
  for (int i = 0; i < 3; ++i) scan({});
  check(waitFor(v, 1.0, [&] { return statusHas(v, "no field 'z'"); }),
        "a PointCloud2 without z: the status names the topic and the field");
  check(waitFor(v, 1.0, [&] { return statusHas(v, "point_step = 12"); }),
        "a PointCloud2 with a wrong point_step: the status names it");
  check(waitFor(v, 1.0, [&] { return answered(v, nan_stamp, false); }),
        "a PointCloud2 with NaN points still gets a path");
  const std::string counted = "\"dropped_nonfinite_points\":" + std::to_string(nan_points);
  check(waitFor(v, 1.0, [&] { return statusHas(v, counted); }),
        "its " + std::to_string(nan_points) + " NaN points are counted in the status");
}

void jumpPhase(Vehicle& v, std::size_t* k, double rate) {
  ros::WallRate r(rate);
  for (int i = 0; i < 3; ++i, r.sleep()) v.publishScan((*k)++, {});
  v.publishScan((*k)++, {}, 20.0);
  r.sleep();
  ros::Time last;
  for (int i = 0; i < 4; ++i, r.sleep()) last = v.publishScan((*k)++, {});
  check(waitFor(v, 1.0, [&] { return statusHas(v, "pose jumped"); }),
        "a 20 m pose jump: the status names it (the scan is rejected)");
  check(waitFor(v, 1.0, [&] { return answered(v, last, false); }),
        "after the jump, paths come back");
}

void slowPhase(Vehicle& v, double rate) {
  const double t0 = v.now();
  publishScans(v, 0, 10, rate);
  check(waitFor(v, 1.0, [&] { return statusHas(v, "\"late\":true"); }),
        "a planner slower than the deadline: the status says late");
  check(waitFor(v, 1.0,
                [&] {
                  return std::any_of(v.paths_.begin(), v.paths_.end(), [&](const PathMsg& p) {
                    return p.poses == 0 && p.received_s > t0;
                  });
                }),
        "the watchdog stops the vehicle (an empty path)");
  check(waitFor(v, 1.0,
                [&] {
                  return std::any_of(v.status_.begin(), v.status_.end(), [](const std::string& s) {
                    return s.find("\"stop_reason\":\"") != std::string::npos &&
                           s.find("\"stop_reason\":\"\"") == std::string::npos;
                  });
                }),
        "the stop has a reason in the status");
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "orfield_test_vehicle");
  const std::string bag = option(argc, argv, "--bag", "");
  const std::string phase = option(argc, argv, "--phase", "normal");
  const std::string report = option(argc, argv, "--report", "/dev/null");
  const std::string label = option(argc, argv, "--label", phase);
  const std::string stamps_file = option(argc, argv, "--stamps", "/dev/null");
  const int scans = std::stoi(option(argc, argv, "--scans", "40"));
  const double rate = std::stod(option(argc, argv, "--rate", "10"));
  BagData data;
  try {
    if (!loadBag(bag, &data)) {
      std::cerr << "FAIL: " << bag << " has no scans with one tf each\n";
      return 1;
    }
  } catch (const std::exception& e) {
    std::cerr << "FAIL: " << bag << ": " << e.what() << "\n";
    return 1;
  }
  ros::AsyncSpinner spinner(2);
  spinner.start();
  Vehicle v(std::move(data));
  if (!v.waitForServe(60.0)) {
    std::cerr << "FAIL: orfield serve did not subscribe to /points within 60 s\n";
    return 1;
  }
  ros::WallDuration(0.5).sleep();  // serve's tf listener gets the static transform
  std::size_t k = static_cast<std::size_t>(scans);
  if (phase == "normal") phaseNormal(v, scans, rate, report, label, stamps_file);
  if (phase == "faults") {
    phaseNormal(v, scans, rate, report, label, stamps_file);
    stopPhase(v, &k, rate);
    malformedPhase(v, &k, rate);
    jumpPhase(v, &k, rate);
  }
  if (phase == "slow") slowPhase(v, rate);
  spinner.stop();
  std::cout << (failures == 0 ? "ALL PASSED" : std::to_string(failures) + " FAILED") << std::endl;
  return failures == 0 ? 0 : 1;
}
