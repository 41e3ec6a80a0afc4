// The authors' RRT* followed to the letter (method-reference §5.2, and §5.4 row `ogm` for the
// Modular baseline): a tree grown in the 2 x 2 block-mean grid (0.32 m cells on KITTI), in the
// grid's continuous cell coordinates, from std::srand(0)'s sequence, with their nearest-node
// rule, Bresenham edges whose cells all count, pseudo targets on the rasterised circle that join
// the tree, and their output selection; the result is the sparse node list in metres (body
// frame). Each departure we measured against (docs/fidelity.md) is a named switch, so one
// setting at a time can be turned back to the own-tree planner's choice.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "orfield/core/expected.hpp"
#include "orfield/core/status.hpp"
#include "orfield/export.hpp"
#include "orfield/plugin/planner.hpp"

namespace orfield::plan {

struct ORFIELD_API AuthorsRrtParams {
  // What the tree minimises: Σ cell energies along the path (mode 2, the field planners) or the
  // number of cells (mode 1, shortest path: the Modular baseline).
  enum class Objective { kFieldEnergy, kCellCount };
  // Where edges may go: anywhere (extend_area 2, an all-ones map) or only through drivable
  // cells of the observation's free space (extend_area 1, Modular).
  enum class Area { kEverywhere, kFreeSpace };
  // Which node ends the path: least accumulated objective among nodes on the circle, or the node
  // nearest the last point of the local OSM route (the Modular baseline's greedy point).
  enum class Goal { kLeastOnCircle, kNearestRouteEnd };
  // Random samples: std::srand(0)'s sequence on [0, 1]^2 with rejection to the disc (the
  // authors'), or a generator seeded by the request (the own-tree planner's).
  enum class Sampler { kGlibcSrand0, kSeeded };
  // Cells of an edge: Bresenham from end cell to end cell (the authors'), or every cell the
  // segment crosses (the own-tree planner's exact traversal).
  enum class EdgeCells { kBresenham, kExact };

  Objective objective = Objective::kFieldEnergy;
  Area area = Area::kEverywhere;
  Goal goal = Goal::kLeastOnCircle;
  int iterations = 1000;
  double radius_m = 20.0;        // circle: floor(radius / search cell) cells (62 on KITTI)
  double step_share = 0.05;      // steer step as a share of the disc diameter (6.2 cells)
  double neighbour_share = 0.1;  // neighbour radius as a share of the diameter (12.4 cells)
  bool downsample = true;        // search on 2 x 2 block means (ScaleRRT)
  Sampler sampler = Sampler::kGlibcSrand0;
  std::uint32_t srand_seed = 0;  // kGlibcSrand0: the std::srand argument (theirs: 0)
  bool same_cell_bonus = true;   // nearest: a node in the sample's cell wins (-1 bonus)
  EdgeCells edge_cells = EdgeCells::kBresenham;
  bool targets_join_tree = true;  // pseudo targets become nodes (choose parent + rewire)
  double root_cone_deg = 180.0;   // edges from the root within this of the heading (180 = any)
  bool record_tree = true;        // keep the tree edges in the debug record

  core::Status validate() const;
};

// Parses the names used in configs ("glibc_srand0" | "seeded", "bresenham" | "exact",
// "field_energy" | "cell_count", "everywhere" | "free_space", "least_on_circle" |
// "nearest_route_end"); the error lists the accepted names.
ORFIELD_API core::Expected<AuthorsRrtParams::Sampler> parseAuthorsSampler(std::string_view name);
ORFIELD_API core::Expected<AuthorsRrtParams::EdgeCells> parseAuthorsEdgeCells(
    std::string_view name);

// The Modular baseline as the authors ran it: cell count, free space only, nearest route end.
ORFIELD_API AuthorsRrtParams authorsModularParams();

// Plans on request.field (required for kFieldEnergy) or, without a field, on the observation's
// grid. kFreeSpace without a matching free space searches everywhere and says so in debug.note;
// kNearestRouteEnd needs the observation's route window. debug.energy is FieldEnergy::path() of
// the returned path on the full-resolution field (NaN without a field).
ORFIELD_API core::Status planAuthorsRrt(const plugin::PlanRequest& request,
                                        const AuthorsRrtParams& params, plugin::PlanResult* result);

}  // namespace orfield::plan
