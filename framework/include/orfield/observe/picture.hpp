// Pictures of observations and fields, as 8-bit RGB images laid out like the grid (row 0 = the
// front edge, forward up): the BEV as RGB, masks, fields as HSV (hue = angle, value = strength)
// with sparse arrows, and polylines (route, curve) drawn over them. PNG through OpenCV.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "orfield/core/or_field.hpp"
#include "orfield/core/path.hpp"
#include "orfield/core/status.hpp"
#include "orfield/core/typed_grid.hpp"
#include "orfield/export.hpp"

namespace orfield::observe {

struct RgbImage {
  int rows = 0, cols = 0;
  std::vector<std::uint8_t> rgb;  // rows * cols * 3, row-major
};

using Rgb = std::array<std::uint8_t, 3>;

// R = mean intensity, G = max height, B = density.
ORFIELD_API RgbImage bevPicture(const core::Grid<std::array<float, 3>>& bev);
// `on` where mask != 0, `off` elsewhere.
ORFIELD_API RgbImage maskPicture(const core::Grid<std::uint8_t>& mask, Rgb on = {255, 255, 255},
                                 Rgb off = {0, 0, 0});
// The one hue map of every field picture (field panels and plan panels): hue = direction in the
// body frame (0 = forward = red, counter-clockwise: left = chartreuse, backwards = cyan, right =
// violet), value = strength clamped to [0, 1] (0 = black). A non-finite vector is black.
ORFIELD_API Rgb directionColour(const Eigen::Vector2f& v);
// directionColour per cell, each cell `scale` x `scale` pixels (1..8); a black arrow every
// `arrow_step` cells along the field (0 = no arrows).
ORFIELD_API RgbImage fieldPicture(const core::OrField& field, int arrow_step = 20, int scale = 1);
// Each pixel repeated `factor` x `factor` times (factor >= 1).
ORFIELD_API RgbImage upscale(const RgbImage& image, int factor);
// Draws a metric polyline of the grid's frame (points outside are clipped).
ORFIELD_API void drawPath(RgbImage* image, const core::GridGeometry& geometry,
                          const core::Path& path, Rgb colour, int thickness = 1);
// Writes a PNG atomically (temporary name, then rename); errors name the file.
ORFIELD_API core::Status writePng(const std::filesystem::path& file, const RgbImage& image);

}  // namespace orfield::observe
