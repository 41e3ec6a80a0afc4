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
    if (source.route_topic.empty() && route_file.empty()) {
      return core::invalidArgument(
          "ros1: route_topic and route_file are both empty: give one of them");
    }
    if (output_frame != "map" && output_frame != "lidar") {
      return core::invalidArgument("ros1: output_frame = \"" + output_frame +
                                   "\" must be map or lidar");
    }
    if (!(future_length_m > 0.0)) return core::invalidArgument("ros1: future_length_m must be > 0");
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
