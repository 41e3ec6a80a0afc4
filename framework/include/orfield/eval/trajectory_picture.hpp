// Trajectory picture: a top-down PNG of one scene in the map frame [m] (x right, y up, equal
// scaling on both axes) with the ground-truth trajectory (solid black), the OSM route (dashed
// grey) and the fused trajectory of each method (distinct colours, anti-aliased), a legend with
// the method names and a scale bar in metres. Used to show the trajectory-level fusion
// (eval/fusion.hpp) over a whole sequence.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "orfield/core/path.hpp"
#include "orfield/core/status.hpp"
#include "orfield/export.hpp"

namespace orfield::eval {

// One method's trajectory in the map frame [m], named in the legend.
struct TrajectoryLayer {
  std::string name;
  core::Path path_map;
};

struct ORFIELD_API TrajectoryPictureOptions {
  int width_px = 1200;     // picture width [px], [200, 10000]; the height follows the extent
  double margin_m = 10.0;  // free border around all drawn points [m], finite and >= 0

  core::Status validate() const;
};

// Writes the picture to `png` atomically. The view fits every finite point of all inputs plus
// the margin; the height is the extent's aspect times the width, kept within [200 px, 4 x width]
// (the content is centred when the range is clamped). Non-finite points are skipped (the
// polyline is broken there). An empty or all-NaN ground truth, or invalid options, is an error
// naming the file, and nothing is written.
ORFIELD_API core::Status writeTrajectoryPicture(const std::filesystem::path& png,
                                                const core::Path& ground_truth_map,
                                                const core::Path& route_map,
                                                const std::vector<TrajectoryLayer>& methods,
                                                const TrajectoryPictureOptions& options = {});

}  // namespace orfield::eval
