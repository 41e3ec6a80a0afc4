// `orfield render`'s pictures of one observation and its fields, written into a folder as
// composed panels (frame_panels.hpp: title "seq S | frame F | ...", legend, direction key, scale
// bar): bev.png (R = intensity, G = height, B = density, with the route window, its curve and the
// ground truth), free_space.png and full_free_space.png (the masks, when the observation has
// them) and field_<id>.png per field source (the one field hue map with arrows, the route curve,
// the free-space edge, the route window and the ground truth). Every field is computed here, on
// the observation; one that fails is listed with its error and gets no picture.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "orfield/core/expected.hpp"
#include "orfield/core/observation.hpp"
#include "orfield/export.hpp"
#include "orfield/observe/field_set.hpp"
#include "orfield/pipeline/reports/frame_panels.hpp"

namespace orfield::pipeline {

struct RenderedField {
  std::string id;
  std::filesystem::path png;  // empty when the source failed
  double compute_ms = 0.0;    // wall time of the compute call
  double mean_strength = 0.0;
  core::Status status;  // a source that failed is listed with its error, no picture
};

struct RenderResult {
  std::vector<std::filesystem::path> pictures;  // in the order written
  std::vector<RenderedField> fields;            // in the field set's order
};

// Creates `out` if needed. Errors (the folder, a PNG that cannot be written) name the path.
ORFIELD_API core::Expected<RenderResult> renderFrame(const core::Observation& observation,
                                                     observe::FieldSet& fields,
                                                     const std::filesystem::path& out,
                                                     const FrameLabel& label);

}  // namespace orfield::pipeline
