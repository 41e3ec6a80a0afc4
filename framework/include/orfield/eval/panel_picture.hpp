// Panel pictures: a picture a person can read without the docs. A panel is a body (a grid
// picture in the ego frame, forward up, or a map picture) with a white title band above it and
// a white key strip on its right holding the legend, the direction key (the field hue wheel, a
// forward arrow or the map axes) and a scale bar in metres. Nothing of the key covers the body.
// Ego-frame drawing: `GridCanvas` maps body-frame points [m] (x forward, y left) onto a grid
// picture of `px_per_cell` pixels per cell through a MapView whose map x is the body's -y (right)
// and map y the body's x (forward). Colours are RGB.
#pragma once

#include <string>
#include <vector>

#include "orfield/core/grid.hpp"
#include "orfield/core/path.hpp"
#include "orfield/core/typed_grid.hpp"
#include "orfield/eval/map_canvas.hpp"
#include "orfield/export.hpp"
#include "orfield/observe/picture.hpp"

namespace orfield::eval {

// A grid picture (ego frame) with the view that draws body-frame points on it.
struct GridCanvas {
  observe::RgbImage image;
  MapView view;  // map point (-y_body, x_body) [m] -> pixel
  int px_per_cell = 1;
};

// `image` must be the grid's picture at `px_per_cell` pixels per cell (rows * px, cols * px).
ORFIELD_API GridCanvas gridCanvas(observe::RgbImage image, const core::GridGeometry& geometry,
                                  int px_per_cell);
// A body-frame path on the canvas (clipped at its edges).
ORFIELD_API void drawEgoPath(GridCanvas* canvas, const core::Path& path_ego, observe::Rgb colour,
                             int thickness, LineStyle style = LineStyle::kSolid);
// A path drawn `thickness` px wide in `colour` on a border of `border` 1 px wider each side.
ORFIELD_API void drawEgoPathOutlined(GridCanvas* canvas, const core::Path& path_ego,
                                     observe::Rgb colour, observe::Rgb border, int thickness,
                                     bool dashed = false);
// Paints the cells of `mask` (non-zero = free) that touch a non-free 4-neighbour in `colour`.
ORFIELD_API void drawMaskEdge(GridCanvas* canvas, const core::Grid<std::uint8_t>& mask,
                              observe::Rgb colour);

// What the key strip explains besides the legend.
enum class DirectionKey {
  kNone,
  kForward,         // an arrow up labelled "forward" (ego-frame pictures)
  kFieldDirection,  // the field hue wheel (hue = direction, brightness = strength) and forward
  kMapAxes,         // the map frame's +x and +y axes
};

struct PanelText {
  std::string title;                // e.g. "seq 00 | frame 100 | field Gr | turn_right"
  std::vector<LegendEntry> legend;  // what each line colour means
  DirectionKey key = DirectionKey::kNone;
  std::string axes_note;  // kMapAxes: a line under the axes (e.g. the frame's origin)
};

struct PixelRect {
  int x = 0, y = 0, w = 0, h = 0;
  bool contains(const PixelRect& o) const {
    return o.x >= x && o.y >= y && o.x + o.w <= x + w && o.y + o.h <= y + h;
  }
  bool overlaps(const PixelRect& o) const {
    return x < o.x + o.w && o.x < x + w && y < o.y + o.h && o.y < y + h;
  }
};

// Where composePanel puts each part, for a body of body_w x body_h pixels.
struct PanelLayout {
  int cols = 0, rows = 0;  // the whole picture
  PixelRect title, body, strip, legend, key, scale_bar;
};

ORFIELD_API PanelLayout panelLayout(int body_w, int body_h, const PanelText& text);

// The panel: the body at layout.body, the title, the legend, the key and a scale bar of the
// body's `view` scale (a round length that fits the strip).
ORFIELD_API observe::RgbImage composePanel(const observe::RgbImage& body, const MapView& view,
                                           const PanelText& text);

}  // namespace orfield::eval
