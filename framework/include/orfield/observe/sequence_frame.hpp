// Frames of a recorded KITTI-layout sequence for the observation pipeline: the scan (with
// labels), the pose, the route (guidance_osm.txt, else the driven trajectory) and the ground
// truth: the future path in the ego frame and the full observation (past and future scans).
#pragma once

#include <cstddef>

#include "orfield/core/expected.hpp"
#include "orfield/core/frame.hpp"
#include "orfield/export.hpp"
#include "orfield/io/kitti_sequence_reader.hpp"

namespace orfield::observe {

struct SequenceFrameOptions {
  int full_scans = 6;                 // paper: n = 6 past-and-future scans (+ the last of the run)
  double window_half_m = 32.0;        // poses inside |x|, |y| <= this (ego frame) form the run
  bool route_from_trajectory = true;  // no guidance_osm.txt: use the driven trajectory
};

// The contiguous run of pose indices around `index` inside the BEV window (ego frame at index).
ORFIELD_API std::pair<std::size_t, std::size_t> inWindowRun(const std::vector<core::Pose3>& poses,
                                                            std::size_t index, double half_m);

ORFIELD_API core::Expected<core::Frame> loadSequenceFrame(const io::KittiSequence& sequence,
                                                          std::size_t index,
                                                          const SequenceFrameOptions& options);

}  // namespace orfield::observe
