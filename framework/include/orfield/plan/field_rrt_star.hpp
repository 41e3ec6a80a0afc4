// Field-RRT* (paper §III-C, method-reference §5.2): an RRT* tree grown from the start pose in the
// planning disc, choose-parent and rewire by accumulated field energy, then every cell of the
// planning circle is connected as a pseudo target and the least-energy one wins. Metres.
#pragma once

#include <string>
#include <string_view>

#include "orfield/core/expected.hpp"
#include "orfield/core/status.hpp"
#include "orfield/export.hpp"
#include "orfield/plugin/planner.hpp"

namespace orfield::plan {

struct ORFIELD_API FieldRrtStarParams {
  int iterations = 1000;             // random samples
  double radius_m = 20.0;            // planning disc and circle radius [m]
  double step_m = 1.0;               // steer step [m]
  double neighbour_radius_m = 2.0;   // choose-parent / rewire radius [m]
  double root_cone_deg = 90.0;       // edges leaving the start stay within this of the heading
  bool downsample = false;           // search on 2 x 2 block means (the authors' ScaleRRT)
  double obstacle_weight = 0.0;      // energy per non-drivable cell when free space exists
  double target_phase_share = 0.25;  // part of the time budget kept for the pseudo targets
  bool record_tree = true;           // keep the tree edges in the debug record

  core::Status validate() const;
};

// Named step / neighbour-radius profiles: "paper_kitti" (1 m / 2 m, the paper's text on KITTI),
// "paper_campus" (0.75 m / 1.5 m) and "authors_code" (1.98 m / 3.97 m, what the released code
// effectively uses after its 2x downsampling, with downsample on). Other fields keep defaults.
ORFIELD_API core::Expected<FieldRrtStarParams> fieldRrtStarProfile(std::string_view name);

// Plans on request.field (required) from request.start with a generator seeded by
// request.seed (same seed, same path). debug.energy is FieldEnergy::path() of the returned
// path on the full-resolution field; debug.iterations counts samples drawn.
ORFIELD_API core::Status planFieldRrtStar(const plugin::PlanRequest& request,
                                          const FieldRrtStarParams& params,
                                          plugin::PlanResult* result);

}  // namespace orfield::plan
