// Panels a person can read: the layout keeps the title, legend, key and scale bar inside the
// picture and off the body; the composed picture holds the body unchanged, text in the title band,
// each legend colour in the legend box, the field hue wheel with forward (red) on top; ego-frame
// points land where the grid convention puts them; the free-space edge marks only edge cells.
#include "orfield/eval/panel_picture.hpp"

#include <gtest/gtest.h>

namespace orfield::eval {
namespace {

observe::Rgb pixel(const observe::RgbImage& img, int x, int y) {
  const std::size_t k = 3 * (static_cast<std::size_t>(y) * img.cols + x);
  return {img.rgb[k], img.rgb[k + 1], img.rgb[k + 2]};
}

int countIn(const observe::RgbImage& img, const PixelRect& r, observe::Rgb colour) {
  int n = 0;
  for (int y = r.y; y < r.y + r.h; ++y) {
    for (int x = r.x; x < r.x + r.w; ++x) n += pixel(img, x, y) == colour;
  }
  return n;
}

int countDark(const observe::RgbImage& img, const PixelRect& r) {
  int n = 0;
  for (int y = r.y; y < r.y + r.h; ++y) {
    for (int x = r.x; x < r.x + r.w; ++x) {
      const observe::Rgb c = pixel(img, x, y);
      n += c[0] < 80 && c[1] < 80 && c[2] < 80;
    }
  }
  return n;
}

observe::RgbImage filled(int rows, int cols, observe::Rgb c) {
  observe::RgbImage img{rows, cols, {}};
  for (int i = 0; i < rows * cols; ++i) img.rgb.insert(img.rgb.end(), c.begin(), c.end());
  return img;
}

PanelText sampleText() {
  PanelText t;
  t.title = "seq 00 | frame 100 | field Gr | turn_left";
  t.legend = {{"ground truth", {0, 0, 0}, LineStyle::kSolid},
              {"IOr/Bez", {60, 180, 75}, LineStyle::kSolid},
              {"Mo", {230, 25, 75}, LineStyle::kSolid}};
  t.key = DirectionKey::kFieldDirection;
  return t;
}

TEST(PanelLayout, EveryPartIsInsideThePictureAndOffTheBody) {
  for (const auto& [w, h] : {std::pair{800, 800}, std::pair{200, 200}, std::pair{1200, 300}}) {
    const PanelText text = sampleText();
    const PanelLayout l = panelLayout(w, h, text);
    const PixelRect all{0, 0, l.cols, l.rows};
    for (const PixelRect& r : {l.title, l.body, l.strip, l.legend, l.key, l.scale_bar}) {
      EXPECT_TRUE(all.contains(r)) << w << " x " << h;
      EXPECT_GT(r.w, 0);
      EXPECT_GT(r.h, 0);
    }
    EXPECT_EQ(l.body.w, w);
    EXPECT_EQ(l.body.h, h);
    for (const PixelRect& r : {l.title, l.legend, l.key, l.scale_bar}) {
      EXPECT_FALSE(r.overlaps(l.body)) << w << " x " << h;
    }
    EXPECT_FALSE(l.legend.overlaps(l.key));
    EXPECT_FALSE(l.key.overlaps(l.scale_bar));
    EXPECT_TRUE(l.strip.contains(l.legend));
    EXPECT_EQ(l.legend.w, legendSizePx(text.legend)[0]);
    EXPECT_EQ(l.legend.h, legendSizePx(text.legend)[1]);
  }
}

TEST(PanelLayout, ALongLegendWidensTheStripAndLengthensThePicture) {
  PanelText text = sampleText();
  for (int i = 0; i < 40; ++i)
    text.legend.push_back({"a rather long method name " + std::to_string(i), {1, 2, 3}});
  const PanelLayout l = panelLayout(200, 200, text);
  EXPECT_GE(l.rows, l.scale_bar.y + l.scale_bar.h);
  EXPECT_GE(l.strip.w, l.legend.w);
}

TEST(ComposePanel, KeepsTheBodyAndDrawsTitleLegendAndHueWheel) {
  const observe::Rgb body_colour = {10, 200, 240};
  const observe::RgbImage body = filled(400, 400, body_colour);
  MapView view;
  view.scale = 12.5;  // 0.08 m per px
  view.cols = view.rows = 400;
  const PanelText text = sampleText();
  const observe::RgbImage img = composePanel(body, view, text);
  const PanelLayout l = panelLayout(400, 400, text);
  ASSERT_EQ(img.cols, l.cols);
  ASSERT_EQ(img.rows, l.rows);
  EXPECT_EQ(countIn(img, l.body, body_colour), 400 * 400);
  EXPECT_GT(countDark(img, l.title), 200);  // the title's text
  for (const LegendEntry& e : text.legend)
    EXPECT_GT(countIn(img, l.legend, e.colour), 20) << e.text;
  // The hue wheel: red (forward) above its centre, cyan-ish (backwards) below.
  const int cx = l.key.x + l.key.w / 2, cy = l.key.y + 18 + 55;
  const observe::Rgb top = pixel(img, cx, cy - 45), bottom = pixel(img, cx, cy + 45);
  EXPECT_GT(top[0], 180);
  EXPECT_LT(top[1], 60);
  EXPECT_LT(bottom[0], 60);
  EXPECT_GT(bottom[2], 150);
  EXPECT_GT(countDark(img, l.scale_bar), 50);  // the bar and its length
}

TEST(ComposePanel, WithoutTheKeyTheTitleAndTheBarAreStillThere) {
  const observe::RgbImage body = filled(300, 300, {255, 255, 255});
  MapView view;
  view.scale = 2.0;
  view.cols = view.rows = 300;
  PanelText text;
  text.title = "fused trajectories";
  const observe::RgbImage img = composePanel(body, view, text);
  const PanelLayout l = panelLayout(300, 300, text);
  EXPECT_GT(countDark(img, l.title), 100);
  EXPECT_GT(countDark(img, l.scale_bar), 50);
}

TEST(GridCanvas, ForwardIsUpAndLeftIsLeft) {
  const auto g = core::GridGeometry::centred(0.5, 40, 40);  // 20 m x 20 m, ego at the centre
  GridCanvas canvas = gridCanvas(filled(80, 80, {255, 255, 255}), g, 2);
  core::Path forward;
  forward.points = {{0.0, 0.0}, {8.0, 0.0}};
  drawEgoPath(&canvas, forward, {255, 0, 0}, 1);
  // 8 m forward is 16 cells = 32 px above the ego at (40, 40).
  EXPECT_LT(pixel(canvas.image, 40, 20)[1],
            64);  // red drawn on the column of the ego (anti-aliased)
  EXPECT_EQ(pixel(canvas.image, 40, 60)[1], 255);  // nothing behind
  core::Path left;
  left.points = {{0.0, 0.0}, {0.0, 8.0}};
  drawEgoPath(&canvas, left, {0, 0, 255}, 1);
  EXPECT_LT(pixel(canvas.image, 20, 40)[0], 64);  // blue to the left of the ego
  EXPECT_EQ(pixel(canvas.image, 60, 40)[0], 255);
}

TEST(GridCanvas, TheMaskEdgeMarksOnlyCellsBesideNonFreeOnes) {
  const auto g = core::GridGeometry::centred(1.0, 10, 10);
  core::Grid<std::uint8_t> mask(g, 0);
  for (int r = 2; r < 8; ++r) {
    for (int c = 2; c < 8; ++c) mask.at({r, c}) = 1;
  }
  GridCanvas canvas = gridCanvas(filled(20, 20, {255, 255, 255}), g, 2);
  drawMaskEdge(&canvas, mask, {0, 0, 0});
  EXPECT_EQ(pixel(canvas.image, 2 * 2, 2 * 5), (observe::Rgb{0, 0, 0}));        // cell (5, 2): edge
  EXPECT_EQ(pixel(canvas.image, 2 * 5, 2 * 5), (observe::Rgb{255, 255, 255}));  // inside
  EXPECT_EQ(pixel(canvas.image, 0, 0), (observe::Rgb{255, 255, 255}));          // not free
  EXPECT_EQ(countIn(canvas.image, {0, 0, 20, 20}, {0, 0, 0}), 20 * 4);  // 20 edge cells, 4 px each
}

}  // namespace
}  // namespace orfield::eval
