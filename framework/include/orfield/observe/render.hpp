// Pictures of one observation and its fields into a folder: bev.png (RGB features),
// free_space.png / full_free_space.png, and field_<id>.png per source (HSV: hue = angle,
// value = strength, sparse arrows) with the route window (white) and curve (magenta) over it.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "orfield/core/expected.hpp"
#include "orfield/core/observation.hpp"
#include "orfield/export.hpp"
#include "orfield/observe/field_set.hpp"

namespace orfield::observe {

struct RenderedField {
  std::string id;
  std::filesystem::path png;
  double compute_ms = 0.0;
  double mean_strength = 0.0;
  core::Status status;  // a source that failed is listed with its error, no picture
};

struct RenderResult {
  std::vector<std::filesystem::path> pictures;
  std::vector<RenderedField> fields;
};

ORFIELD_API core::Expected<RenderResult> renderObservation(const core::Observation& observation,
                                                           FieldSet& fields,
                                                           const std::filesystem::path& out);

}  // namespace orfield::observe
