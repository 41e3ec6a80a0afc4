// Trajectory picture: a top-down PNG of one scene in the map frame [m] (x right, y up, equal
// scaling on both axes), framed on the driven part (the ground truth plus the margin; the OSM
// route and the methods are clipped to that frame), with the ground-truth trajectory (solid
// black), the OSM route (dashed grey) and the fused trajectory of each method (its run colour,
// anti-aliased), a title, and in a key strip beside the map (eval/panel_picture.hpp) a legend
// with the method names, the map axes and a scale bar in metres. Used to show the
// trajectory-level fusion (eval/fusion.hpp) over a whole sequence.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "orfield/core/path.hpp"
#include "orfield/core/status.hpp"
#include "orfield/eval/map_canvas.hpp"
#include "orfield/export.hpp"
#include "orfield/observe/picture.hpp"

namespace orfield::eval {

// One method's trajectory in the map frame [m], named in the legend, drawn in `colour` (a run
// passes pipeline::methodColour of the method's index; the default is palette colour 0).
struct TrajectoryLayer {
  std::string name;
  core::Path path_map;
  observe::Rgb colour = {230, 25, 75};
};

struct ORFIELD_API TrajectoryPictureOptions {
  int width_px = 1200;     // picture width [px], [200, 10000]; the height follows the extent
  double margin_m = 10.0;  // free border around the ground truth [m], finite and >= 0
  std::string title;       // drawn in the title band (empty: "fused trajectories")
  std::string axes_note;   // a line under the map axes (e.g. where the map frame's origin is)

  core::Status validate() const;
};

// Writes the picture to `png` atomically. The map part is `width_px` wide and fits every finite
// point of the ground truth (and the methods' points near it, trajectoryFrame) plus the margin; its
// height is the extent's aspect times the width, kept within [200 px, 4 x width] (the content is
// centred when the range is clamped). Non-finite points are skipped (the polyline is broken there).
// An empty or all-NaN ground truth, or invalid options, is an error naming the file, and nothing is
// written.
ORFIELD_API core::Status writeTrajectoryPicture(const std::filesystem::path& png,
                                                const core::Path& ground_truth_map,
                                                const core::Path& route_map,
                                                const std::vector<TrajectoryLayer>& methods,
                                                const TrajectoryPictureOptions& options = {});

// The map view writeTrajectoryPicture draws with: the frame around the ground truth and the
// methods' points within kMethodReachM of the ground truth's bounding box (a method that strays
// farther is clipped, so the frame stays on the driven part).
inline constexpr double kMethodReachM = 25.0;
ORFIELD_API MapView trajectoryFrame(const core::Path& ground_truth_map,
                                    const std::vector<TrajectoryLayer>& methods = {},
                                    const TrajectoryPictureOptions& options = {});

}  // namespace orfield::eval
