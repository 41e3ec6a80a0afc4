// The ros1 driver's parameters (schema.yaml), read and validated once at configure.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

#include "online_node.hpp"
#include "orfield/core/status.hpp"
#include "ros1_types.hpp"

namespace orfield::ros1 {

struct Params {
  std::string bag;
  std::string sequence = "ros1";
  int max_frames = -1;
  bool ground_truth = true;
  double future_length_m = 60.0;
  std::string route_file;
  std::string gps_file;  // GPS CSV (time_s,lat,lon,...) on the scans' clock
  std::string
      osm_route_file;  // the route as lat/lon (route CSV, as `orfield osm register --route`)
  int registration_min_fixes = 20;
  double registration_min_travel_m = 30.0;
  double registration_min_turn_deg = 60.0;
  int registration_every_fixes = 50;
  SourceOptions source;
  OnlineOptions live;  // its `source` is filled by online()
  double pose_jump_m = 5.0;
  std::string output_frame = "map";
  int marker_stride = 10;
  double marker_min_strength = 0.05;

  core::Status validate() const {
    if (source.points_topic.empty())
      return core::invalidArgument("ros1: points_topic = \"\" must name a topic");
    if (source.map_frame.empty())
      return core::invalidArgument("ros1: map_frame = \"\" must name a frame");
    ORFIELD_RETURN_IF_ERROR(validateRouteSource());
    if (output_frame != "map" && output_frame != "lidar") {
      return core::invalidArgument("ros1: output_frame = \"" + output_frame +
                                   "\" must be map or lidar");
    }
    if (!(future_length_m > 0.0)) return core::invalidArgument("ros1: future_length_m must be > 0");
    return core::Status::ok();
  }

  bool gpsRoute() const {
    return !source.navsat_topic.empty() || !gps_file.empty() || !osm_route_file.empty();
  }

  // Exactly one route source: route_topic, route_file, or GPS (navsat_topic or gps_file) + OSM
  // (osm_route_file).
  core::Status validateRouteSource() const {
    const int sources =
        (source.route_topic.empty() ? 0 : 1) + (route_file.empty() ? 0 : 1) + (gpsRoute() ? 1 : 0);
    const std::string keys = "route_topic = \"" + source.route_topic + "\", route_file = \"" +
                             route_file + "\", GPS + OSM (navsat_topic = \"" + source.navsat_topic +
                             "\", gps_file = \"" + gps_file + "\", osm_route_file = \"" +
                             osm_route_file + "\")";
    if (sources != 1) {
      return core::invalidArgument("ros1: give exactly one route source, not " +
                                   std::to_string(sources) + ": " + keys +
                                   " (set the others to \"\")");
    }
    if (!gpsRoute()) return core::Status::ok();
    if (osm_route_file.empty())
      return core::invalidArgument("ros1: GPS route: osm_route_file is empty: " + keys);
    if (source.navsat_topic.empty() == gps_file.empty()) {
      return core::invalidArgument(
          "ros1: GPS route: give exactly one of navsat_topic and gps_file: " + keys);
    }
    return core::Status::ok();
  }

  OnlineOptions online() const {
    OnlineOptions o = live;
    o.source = source;
    return o;
  }
};

inline core::Status readParams(const YAML::Node& p, Params* out) {
  try {
    auto str = [&](const char* key) { return p[key] ? p[key].as<std::string>() : std::string(); };
    out->bag = str("bag");
    out->sequence = p["sequence"].as<std::string>();
    out->max_frames = p["max_frames"].as<int>();
    out->ground_truth = p["ground_truth"].as<bool>();
    out->future_length_m = p["future_length_m"].as<double>();
    out->route_file = str("route_file");
    out->gps_file = str("gps_file");
    out->osm_route_file = str("osm_route_file");
    out->registration_min_fixes = p["registration_min_fixes"].as<int>();
    out->registration_min_travel_m = p["registration_min_travel_m"].as<double>();
    out->registration_min_turn_deg = p["registration_min_turn_deg"].as<double>();
    out->registration_every_fixes = p["registration_every_fixes"].as<int>();
    out->source.navsat_topic = str("navsat_topic");
    out->source.points_topic = str("points_topic");
    out->source.odometry_topic = str("odometry_topic");
    out->source.route_topic = str("route_topic");
    out->source.map_frame = str("map_frame");
    out->source.lidar_frame = str("lidar_frame");
    out->source.pose_tolerance_s = p["pose_tolerance_s"].as<double>();
    out->source.fields.intensity = str("intensity_field");
    out->source.fields.label = str("label_field");
    out->source.fields.intensity_scale = p["intensity_scale"].as<double>();
    out->live.node_name = str("node_name");
    out->live.path_topic = str("path_topic");
    out->live.markers_topic = str("markers_topic");
    out->live.grid_topic = str("grid_topic");
    out->live.status_topic = str("status_topic");
    out->live.points_queue = p["points_queue"].as<int>();
    out->live.odometry_queue = p["odometry_queue"].as<int>();
    out->live.publish_queue = p["publish_queue"].as<int>();
    out->live.message_timeout_s = p["message_timeout_s"].as<double>();
    out->live.pose_timeout_s = p["pose_timeout_s"].as<double>();
    out->live.master_timeout_s = p["master_timeout_s"].as<double>();
    out->pose_jump_m = p["pose_jump_m"].as<double>();
    out->output_frame = str("output_frame");
    out->marker_stride = p["marker_stride"].as<int>();
    out->marker_min_strength = p["marker_min_strength"].as<double>();
  } catch (const YAML::Exception& e) {
    return core::invalidArgument(std::string("ros1: bad parameter: ") + e.what());
  }
  return core::Status::ok();
}

}  // namespace orfield::ros1
