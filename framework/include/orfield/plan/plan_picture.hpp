// Pictures of a planning result (PNG): the field as colour (hue = direction, brightness =
// strength), the tree or the candidates, the chosen path and the start pose, drawn in the grid's
// image convention (forward up, left on the left; one pixel per cell times `scale`).
#pragma once

#include <filesystem>

#include "orfield/core/or_field.hpp"
#include "orfield/core/status.hpp"
#include "orfield/export.hpp"
#include "orfield/plugin/planner.hpp"

namespace orfield::plan {

struct ORFIELD_API PlanPictureOptions {
  int scale = 2;                // output pixels per cell (1..8)
  bool draw_tree = true;        // debug.tree edges
  bool draw_candidates = true;  // debug.candidates (every 4th, to stay readable)

  core::Status validate() const;
};

// Writes the picture atomically (temporary file, then rename). Errors name the file.
ORFIELD_API core::Status writePlanPicture(const std::filesystem::path& png,
                                          const core::OrField& field,
                                          const plugin::PlanResult& result,
                                          const core::Pose2& start = {},
                                          const PlanPictureOptions& options = {});

}  // namespace orfield::plan
