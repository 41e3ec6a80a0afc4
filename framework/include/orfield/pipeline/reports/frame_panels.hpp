// The panels of one frame, shared by the ablation run's pictures (run_viz.hpp) and `orfield
// render` (render_frame.hpp): a field panel (the field's hue map with arrows, the route curve,
// the free-space edge, the OSM route window and the ground truth), a BEV panel (R = intensity,
// G = height, B = density, with the route window, its curve and the ground truth) and a
// free-space panel (the mask). Each is a composed eval panel: title "seq S | frame F | what[ |
// category]", legend, direction key (field hue wheel or forward arrow) and scale bar. Bodies are
// ego-frame grid pictures, forward up, kPanelScale pixels per cell.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "orfield/core/observation.hpp"
#include "orfield/core/or_field.hpp"
#include "orfield/core/path.hpp"
#include "orfield/core/typed_grid.hpp"
#include "orfield/eval/panel_picture.hpp"
#include "orfield/export.hpp"
#include "orfield/observe/picture.hpp"

namespace orfield::pipeline {

inline constexpr int kPanelScale = 2;  // panel pixels per grid cell

// The overlay colours of every panel (RGB).
namespace panel_colour {
inline constexpr observe::Rgb kBlack = {0, 0, 0};
inline constexpr observe::Rgb kWhite = {255, 255, 255};
inline constexpr observe::Rgb kCurveGrey = {200, 200, 200};  // the route curve
inline constexpr observe::Rgb kEgoYellow = {255, 255, 0};
inline constexpr observe::Rgb kFreeGreen = {70, 120, 70};  // free cells of a mask body
inline constexpr observe::Rgb kNotFree = {35, 35, 35};
}  // namespace panel_colour

// What a panel's title names: the frame and, when known, its manoeuvre category.
struct FrameLabel {
  std::string sequence;  // e.g. "00"
  std::int64_t frame = 0;
  std::string category;  // empty: not shown
};

// "seq S | frame F | what[ | category]".
ORFIELD_API std::string panelTitle(const FrameLabel& label, const std::string& what);

// The context over field and plan panels, in this order: free-space edge (black cells), OSM route
// window (dashed white on black), ground truth (black on white, when it has two points); each
// drawn one gets its legend entry.
ORFIELD_API void drawPanelContext(eval::GridCanvas* canvas, const core::Observation& observation,
                                  const core::Path& truth, std::vector<eval::LegendEntry>* legend);

// The ego at the origin, forward (the panel's up), as a yellow arrow on black, with its legend
// entry; drawn last, on top of everything.
ORFIELD_API void drawEgoArrow(eval::GridCanvas* canvas, std::vector<eval::LegendEntry>* legend);

// A panel before composing: the drawn body and what its title band and key strip will hold.
struct FramePanel {
  eval::GridCanvas canvas;
  eval::PanelText text;
};

// The picture: eval::composePanel of the body, its view (the scale bar) and the text.
ORFIELD_API observe::RgbImage composed(const FramePanel& panel);

// The field `id` of the frame (key: the field hue wheel).
ORFIELD_API FramePanel fieldPanel(const FrameLabel& label, const std::string& id,
                                  const core::OrField& field, const core::Observation& observation,
                                  const core::Path& truth);

// The BEV features as RGB (key: forward); `truth` may be empty.
ORFIELD_API FramePanel bevPanel(const FrameLabel& label, const core::Observation& observation,
                                const core::Path& truth);

// A free-space mask of the observation's grid (non-zero = free), titled `what` (key: forward).
ORFIELD_API FramePanel freeSpacePanel(const FrameLabel& label, const std::string& what,
                                      const core::Grid<std::uint8_t>& mask,
                                      const core::Observation& observation);

}  // namespace orfield::pipeline
