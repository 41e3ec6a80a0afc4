// Recorder: runs the simulator along the ego route and writes a SemanticKITTI-layout sequence
// (OUT/sequences/NN/velodyne/%06d.bin, labels/%06d.label, poses.txt in the camera-0 convention,
// calib.txt with KITTI's Tr, times.txt, guidance_osm.txt, map.osm, the noise-free truth beside
// them, and town.png). Every file is written atomically (temporary name, then rename).
#pragma once

#include <filesystem>
#include <functional>

#include "orfield/core/expected.hpp"
#include "orfield/export.hpp"
#include "orfield/sim/sim_config.hpp"

namespace orfield::sim {

struct RecordSummary {
  std::filesystem::path sequence_dir;
  int frames = 0;               // written (the route may end before the requested count)
  double route_length_m = 0.0;  // noisy guidance length
  double mean_points = 0.0;     // per scan
  double osm_offset_m = 0.0;
  double osm_rotation_deg = 0.0;
};

// progress(frame_done, frames_total) after every frame (may be empty).
ORFIELD_API core::Expected<RecordSummary> recordSequence(
    const SimConfig& config, const std::filesystem::path& out,
    const std::function<void(int, int)>& progress = {});

// town.png bytes: ground classes, buildings, noisy OSM ways (red), the route (blue), the driven
// trajectory (green). Pixel = one ground cell; north up.
ORFIELD_API core::Expected<std::string> renderTownPng(const Town& town, const geo::RoadGraph& noisy,
                                                      const core::Path& route,
                                                      const std::vector<core::Pose2>& driven);

}  // namespace orfield::sim
