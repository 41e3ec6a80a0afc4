// Pictures of a planning result: the field in the one hue map of every field picture
// (observe::directionColour: hue = direction, brightness = strength), muted towards grey so the
// lines over it stand out, the tree (white) or the candidates (light grey), the chosen path
// (outlined in black) and the start pose (a yellow arrow), drawn in the grid's image convention
// (forward up, left on the left; `scale` pixels per cell). The run's panels
// (pipeline/reports/run_viz.hpp) add the route window, the ground truth, the free-space edge, a
// title and a key (eval/panel_picture.hpp).
#pragma once

#include <filesystem>

#include "orfield/core/expected.hpp"
#include "orfield/core/or_field.hpp"
#include "orfield/core/status.hpp"
#include "orfield/export.hpp"
#include "orfield/observe/picture.hpp"
#include "orfield/plugin/planner.hpp"

namespace orfield::plan {

struct ORFIELD_API PlanPictureOptions {
  int scale = 2;                             // output pixels per cell (1..8)
  bool draw_tree = true;                     // debug.tree edges
  bool draw_candidates = true;               // debug.candidates (every 4th, to stay readable)
  observe::Rgb path_colour = {230, 25, 75};  // the chosen path (the method's colour in a run)
  double field_weight = 0.6;                 // share of the field colour against mid grey, (0, 1]
  // Drawn instead of the field when set (RGB, the grid's size times `scale`; not owned).
  const observe::RgbImage* background = nullptr;

  core::Status validate() const;
};

// The picture in memory (RGB). Errors: invalid options, an empty field.
ORFIELD_API core::Expected<observe::RgbImage> planPicture(const core::OrField& field,
                                                          const plugin::PlanResult& result,
                                                          const core::Pose2& start = {},
                                                          const PlanPictureOptions& options = {});

// Writes planPicture atomically (temporary file, then rename). Errors name the file.
ORFIELD_API core::Status writePlanPicture(const std::filesystem::path& png,
                                          const core::OrField& field,
                                          const plugin::PlanResult& result,
                                          const core::Pose2& start = {},
                                          const PlanPictureOptions& options = {});

}  // namespace orfield::plan
