// Map canvas: drawing in a scene's map frame [m] on an 8-bit RGB picture (x right, y up, equal
// scaling on both axes): the view that fits an extent, anti-aliased polylines (solid or dashed;
// a non-finite point breaks the line), crosses and arrows, a legend box and a scale bar in
// metres. The trajectory picture (eval/trajectory_picture.hpp) and the drive report
// (pipeline/reports/drive_report.hpp) draw with it. Colours are RGB.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "orfield/core/path.hpp"
#include "orfield/export.hpp"
#include "orfield/observe/picture.hpp"

namespace orfield::eval {

// Map frame [m] -> picture [px]: col = (x - x0) scale + c0, row = (y1 - y) scale + r0.
struct ORFIELD_API MapView {
  double x0 = 0.0, y1 = 0.0;  // the map point drawn at (c0, r0) [m]
  double scale = 1.0;         // [px / m]
  double c0 = 0.0, r0 = 0.0;  // [px]
  int rows = 0, cols = 0;

  Eigen::Vector2d toPixel(const Eigen::Vector2d& p_m) const;  // (col, row), sub-pixel
  Eigen::Vector2d toMap(const Eigen::Vector2d& px) const;
};

// The view `width_px` wide that shows [lo, hi] (at least 1 m either way) plus `margin_m` on
// every side; the height follows the aspect, kept within [200 px, 4 x width] (the content is
// centred when clamped). width_px > 0, lo <= hi finite.
ORFIELD_API MapView fitMapView(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, int width_px,
                               double margin_m);

// A picture of the view's size filled with `fill`.
ORFIELD_API observe::RgbImage blankPicture(const MapView& view, observe::Rgb fill);

// kOutlined: a line in its colour with a black border 1 px wide (for light colours: white on a
// white legend). kCross: legend entries of crosses only.
enum class LineStyle { kSolid, kDashed, kOutlined, kCross };

// Draws `path` (map frame); kDashed: dashes of 10 px with gaps of 7 px along the line.
ORFIELD_API void drawMapPath(observe::RgbImage* image, const MapView& view, const core::Path& path,
                             observe::Rgb colour, int thickness,
                             LineStyle style = LineStyle::kSolid);
// An x-shaped cross of `size_px` centred on `p_m`.
ORFIELD_API void drawMapCross(observe::RgbImage* image, const MapView& view,
                              const Eigen::Vector2d& p_m, observe::Rgb colour, int size_px,
                              int thickness);
// An arrow from `p_m` towards `yaw` (map frame, CCW from +x) of `length_px`.
ORFIELD_API void drawMapArrow(observe::RgbImage* image, const MapView& view,
                              const Eigen::Vector2d& p_m, double yaw, observe::Rgb colour,
                              int length_px, int thickness);

struct LegendEntry {
  std::string text;
  observe::Rgb colour{};
  LineStyle style = LineStyle::kSolid;
};
// The size of drawLegend's box for these entries: {width, height} [px].
ORFIELD_API std::array<int, 2> legendSizePx(const std::vector<LegendEntry>& entries);
// A white, black-framed box with a sample and the text of each entry, its top-left corner at
// (x_px, y_px).
ORFIELD_API void drawLegend(observe::RgbImage* image, const std::vector<LegendEntry>& entries,
                            int x_px = 8, int y_px = 8);
// `text` in black on a white band at the top centre of the picture (about 30 px high).
ORFIELD_API void drawTitle(observe::RgbImage* image, const std::string& text);
// A bar of a round length (1, 2 or 5 x 10^k m, about a quarter of the width) at the bottom left.
ORFIELD_API void drawScaleBar(observe::RgbImage* image, const MapView& view);
// A bar of the largest round length not longer than `max_len_px` at the view's scale, its left
// end at (x_px, y_px), the length written above it (white box behind; nothing when the view has
// no scale).
ORFIELD_API void drawScaleBarAt(observe::RgbImage* image, const MapView& view, int x_px, int y_px,
                                int max_len_px);

}  // namespace orfield::eval
