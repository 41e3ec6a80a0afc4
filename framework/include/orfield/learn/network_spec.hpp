// NetworkSpec: the shape of a network that reads observation channels and which channels it reads.
// Two kinds: the DeepOrField network (SalsaNext with instance norm, §4 of the method reference)
// maps the input channels on its grid to one output per cell, the angle offset delta in
// half-turns (1 = 180 deg) added to the initial field's angle; the end-to-end baseline
// ("trajectory_cnn") maps them to K waypoints of the future path, body frame, metres. Sizes are
// in channels and grid cells.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "orfield/core/expected.hpp"
#include "orfield/export.hpp"

namespace orfield::learn {

// Observation channels a network may read, in the order they are stacked.
enum class InputGroup {
  kBev,       // 3: mean intensity, max height, density (each 0..1)
  kInitial,   // 2: the initial field's x and y (unit, body frame)
  kDistance,  // 1: distance to the route curve, clipped to [0, 1]
};

struct ORFIELD_API NetworkSpec {
  // "salsanext": the paper's (defaults base 32, downsample 1, depth 4: 6.7 M parameters);
  // "salsanext_lean": the same blocks on a coarser internal grid (defaults below), the
  // shipped default. Both are one module; the name picks the defaults fromYaml() starts from.
  // "trajectory_cnn": the end-to-end baseline (En.): pixel unshuffle by `downsample`, one conv
  // to base_channels, `depth` stride-2 residual stages doubling the channels, a 4 x 4 pool and
  // two linear layers to `waypoints` x 2 coordinates (defaults: trajectory()).
  std::string architecture = "salsanext_lean";
  int base_channels = 16;  // channels of the context blocks; encoder doubles up to 8x
  int downsample = 8;      // input cells per internal cell per axis (pixel unshuffle), 1 = none
  int depth = 1;           // encoder levels with pooling (paper 4)
  int context_blocks = 2;  // ResContextBlocks before the encoder (paper 3)
  double dropout = 0.2;    // Dropout2d in the deeper encoder/decoder levels (paper 0.2)
  std::vector<InputGroup> inputs = {InputGroup::kBev, InputGroup::kInitial, InputGroup::kDistance};
  // trajectory_cnn only: waypoint k (1..waypoints) lies k * waypoint_spacing_m along the path.
  int waypoints = 20;
  double waypoint_spacing_m = 1.25;

  static NetworkSpec paper();  // salsanext, base 32, downsample 1, depth 4
  static NetworkSpec lean();   // salsanext_lean, base 16, downsample 8, depth 1, 2 context blocks
  // trajectory_cnn, base 16, downsample 8, depth 3, 20 waypoints every 1.25 m (25 m ahead)
  static NetworkSpec trajectory();
  // true for trajectory_cnn (waypoints out), false for the field networks (a field out)
  bool predictsTrajectory() const { return architecture == "trajectory_cnn"; }

  core::Status validate() const;
  int inputChannels() const;  // 3 + 2 + 1 with every group
  bool reads(InputGroup group) const;
  // Grid sides must be a multiple of this (downsample * 2^depth; the trajectory network pools
  // whatever is left, so only downsample).
  int sideMultiple() const { return predictsTrajectory() ? downsample : downsample << depth; }
  // Indices of the read channels in the 6-channel sample layout (observe/dataset_format.hpp:
  // 3 BEV, initial x, initial y, distance), in the order they are stacked.
  std::vector<int> channelIndices() const;
  // "bev, initial, distance"
  std::string inputsString() const;

  // Reads a `network:` map: architecture first (its defaults), then base_channels, downsample,
  // depth, context_blocks, dropout, inputs (a list of bev|initial|distance, or one of the
  // shorthands full, -distance, -initial), waypoints, waypoint_spacing_m (trajectory_cnn).
  // Unknown keys and bad values name the key.
  static core::Expected<NetworkSpec> fromYaml(const YAML::Node& node);
  YAML::Node toYaml() const;
};

ORFIELD_API std::string inputGroupName(InputGroup group);
ORFIELD_API core::Expected<InputGroup> parseInputGroup(const std::string& name);

}  // namespace orfield::learn
