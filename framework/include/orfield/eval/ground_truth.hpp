// Ground truth per frame, cut as the reference evaluator cuts it: the future poses in the ego
// frame, restricted to the contiguous run inside the BEV window, cut at the first U-turn ahead
// (an RDP vertex whose segments' cosine is below -0.9) and, when the recent past holds a U-turn,
// limited to the past arc length up to it. Metres, starting at the ego (0, 0).
#pragma once

#include <cstddef>
#include <vector>

#include "orfield/core/path.hpp"
#include "orfield/core/pose.hpp"
#include "orfield/export.hpp"

namespace orfield::eval {

struct ORFIELD_API GroundTruthParams {
  double window_half_m = 32.0;  // keep poses with |x|, |y| below this in the ego frame [m]
  double rdp_epsilon_m = 1.0;   // RDP tolerance for finding U-turns [m]
  double uturn_cos = -0.9;      // an RDP vertex sharper than this cosine is a U-turn
};

// The ground-truth future of frame `index` of a sequence of planar poses (map frame).
ORFIELD_API core::Path futureTrajectory(const std::vector<core::Pose2>& poses_map,
                                        std::size_t index, const GroundTruthParams& params = {});

}  // namespace orfield::eval
