// Panel composition with OpenCV on the RGB buffers (scalars are RGB).
#include "orfield/eval/panel_picture.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

namespace orfield::eval {

namespace {

constexpr int kTitleH = 40;      // title band [px]
constexpr int kStripMinW = 230;  // key strip [px]
constexpr int kPad = 10;         // gaps in the strip [px]
constexpr int kWheelR = 55;      // hue wheel radius [px]
constexpr int kKeyTextH = 44;    // text lines under a key [px]
constexpr int kScaleBarH = 40;   // scale bar box [px]
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

const cv::Scalar kBlack(0, 0, 0);
const cv::Scalar kWhite(255, 255, 255);

cv::Mat wrap(observe::RgbImage* image) {
  return {image->rows, image->cols, CV_8UC3, image->rgb.data()};
}

cv::Rect rect(const PixelRect& r) { return {r.x, r.y, r.w, r.h}; }

int keyHeight(DirectionKey key) {
  switch (key) {
    case DirectionKey::kFieldDirection:
      return 2 * kWheelR + 30 + kKeyTextH;
    case DirectionKey::kForward:
      return 90;
    case DirectionKey::kMapAxes:
      return 110;
    case DirectionKey::kNone:
      return 0;
  }
  return 0;
}

void text(cv::Mat* m, const std::string& s, int x, int y, double scale = 0.45, int thick = 1) {
  cv::putText(*m, s, {x, y}, kFont, scale, kBlack, thick, cv::LINE_AA);
}

// The hue wheel: a pixel at angle a from "up" (counter-clockwise) and radius r shows the field
// vector pointing that way with strength r / R, in the field pictures' colours.
void drawFieldWheel(cv::Mat* m, const PixelRect& key) {
  const int cx = key.x + key.w / 2, cy = key.y + 18 + kWheelR;
  for (int dy = -kWheelR; dy <= kWheelR; ++dy) {
    for (int dx = -kWheelR; dx <= kWheelR; ++dx) {
      const double r = std::hypot(dx, dy);
      if (r > kWheelR) continue;
      const Eigen::Vector2f v(static_cast<float>(-dy / double(kWheelR)),
                              static_cast<float>(-dx / double(kWheelR)));
      const observe::Rgb c = observe::directionColour(v);
      m->at<cv::Vec3b>(cy + dy, cx + dx) = {c[0], c[1], c[2]};
    }
  }
  cv::circle(*m, {cx, cy}, kWheelR, kBlack, 1, cv::LINE_AA);
  text(m, "forward", cx - 28, cy - kWheelR - 5);
  text(m, "left", cx - kWheelR - 36, cy + 5);
  text(m, "right", cx + kWheelR + 4, cy + 5);
  text(m, "back", cx - 18, cy + kWheelR + 16);
  text(m, "field: hue = direction,", key.x + 4, cy + kWheelR + 36);
  text(m, "brightness = strength", key.x + 4, cy + kWheelR + 54);
}

void drawForward(cv::Mat* m, const PixelRect& key) {
  const int cx = key.x + 40, top = key.y + 10, bottom = key.y + 70;
  cv::arrowedLine(*m, {cx, bottom}, {cx, top}, kBlack, 2, cv::LINE_AA, 0, 0.25);
  text(m, "forward", cx + 16, top + 24);
  text(m, "(ego frame, ego", cx + 16, top + 44);
  text(m, "at the arrow's foot)", cx + 16, top + 64);
}

void drawMapAxes(cv::Mat* m, const PixelRect& key, const std::string& note) {
  const int ox = key.x + 30, oy = key.y + 70;
  cv::arrowedLine(*m, {ox, oy}, {ox + 50, oy}, kBlack, 2, cv::LINE_AA, 0, 0.25);
  cv::arrowedLine(*m, {ox, oy}, {ox, oy - 50}, kBlack, 2, cv::LINE_AA, 0, 0.25);
  text(m, "+x", ox + 54, oy + 5);
  text(m, "+y", ox - 8, oy - 56);
  text(m, "map frame [m]", ox + 30, oy - 30);
  if (!note.empty()) text(m, note, key.x + 4, oy + 30, 0.4);
}

}  // namespace

GridCanvas gridCanvas(observe::RgbImage image, const core::GridGeometry& g, int px_per_cell) {
  GridCanvas canvas;
  canvas.px_per_cell = std::max(1, px_per_cell);
  const Eigen::Vector2d origin = g.toCellCoords(Eigen::Vector2d::Zero()) * canvas.px_per_cell;
  canvas.view.x0 = 0.0;
  canvas.view.y1 = 0.0;
  canvas.view.c0 = origin.y();  // (row, col) -> (col, row)
  canvas.view.r0 = origin.x();
  canvas.view.scale = canvas.px_per_cell / g.resolution_m;
  canvas.view.rows = image.rows;
  canvas.view.cols = image.cols;
  canvas.image = std::move(image);
  return canvas;
}

namespace {

core::Path toPanel(const core::Path& ego) {
  core::Path out;
  out.points.reserve(ego.points.size());
  for (const Eigen::Vector2d& p : ego.points) out.points.emplace_back(-p.y(), p.x());
  return out;
}

}  // namespace

void drawEgoPath(GridCanvas* canvas, const core::Path& path_ego, observe::Rgb colour, int thickness,
                 LineStyle style) {
  drawMapPath(&canvas->image, canvas->view, toPanel(path_ego), colour, thickness, style);
}

void drawEgoPathOutlined(GridCanvas* canvas, const core::Path& path_ego, observe::Rgb colour,
                         observe::Rgb border, int thickness, bool dashed) {
  const LineStyle style = dashed ? LineStyle::kDashed : LineStyle::kSolid;
  const core::Path p = toPanel(path_ego);
  drawMapPath(&canvas->image, canvas->view, p, border, thickness + 2, style);
  drawMapPath(&canvas->image, canvas->view, p, colour, thickness, style);
}

void drawMaskEdge(GridCanvas* canvas, const core::Grid<std::uint8_t>& mask, observe::Rgb colour) {
  const int s = canvas->px_per_cell;
  observe::RgbImage& img = canvas->image;
  if (mask.rows() * s != img.rows || mask.cols() * s != img.cols) return;
  const auto free = [&](int r, int c) {
    return r < 0 || c < 0 || r >= mask.rows() || c >= mask.cols() || mask.at({r, c}) != 0;
  };
  for (int r = 0; r < mask.rows(); ++r) {
    for (int c = 0; c < mask.cols(); ++c) {
      if (!mask.at({r, c})) continue;
      if (free(r - 1, c) && free(r + 1, c) && free(r, c - 1) && free(r, c + 1)) continue;
      for (int y = r * s; y < (r + 1) * s; ++y) {
        for (int x = c * s; x < (c + 1) * s; ++x) {
          std::copy(colour.begin(), colour.end(),
                    img.rgb.begin() + 3 * (static_cast<std::ptrdiff_t>(y) * img.cols + x));
        }
      }
    }
  }
}

PanelLayout panelLayout(int body_w, int body_h, const PanelText& text) {
  PanelLayout l;
  const auto [legend_w, legend_h] =
      text.legend.empty() ? std::array<int, 2>{0, 0} : legendSizePx(text.legend);
  const int strip_w = std::max(kStripMinW, legend_w + 2 * kPad);
  l.title = {0, 0, body_w + strip_w, kTitleH};
  l.body = {0, kTitleH, body_w, body_h};
  int y = kTitleH + kPad;
  const int x = body_w + kPad, inner_w = strip_w - 2 * kPad;
  l.legend = {x, y, legend_w, legend_h};
  if (legend_h > 0) y += legend_h + kPad;
  l.key = {x, y, inner_w, keyHeight(text.key)};
  if (l.key.h > 0) y += l.key.h + kPad;
  l.scale_bar = {x, y, inner_w, kScaleBarH};
  y += kScaleBarH + kPad;
  l.cols = body_w + strip_w;
  l.rows = std::max(kTitleH + body_h, y);
  l.strip = {body_w, kTitleH, strip_w, l.rows - kTitleH};
  return l;
}

observe::RgbImage composePanel(const observe::RgbImage& body, const MapView& view,
                               const PanelText& panel_text) {
  const PanelLayout l = panelLayout(body.cols, body.rows, panel_text);
  observe::RgbImage out{
      l.rows, l.cols,
      std::vector<std::uint8_t>(static_cast<std::size_t>(l.rows) * l.cols * 3, 255)};
  cv::Mat m = wrap(&out);
  cv::Mat src(body.rows, body.cols, CV_8UC3, const_cast<std::uint8_t*>(body.rgb.data()));
  src.copyTo(m(rect(l.body)));
  cv::line(m, {l.strip.x, l.strip.y}, {l.strip.x, l.rows - 1}, kBlack, 1);
  cv::line(m, {0, kTitleH - 1}, {l.cols - 1, kTitleH - 1}, kBlack, 1);
  text(&m, panel_text.title, 10, 27, 0.65, 2);
  if (!panel_text.legend.empty()) drawLegend(&out, panel_text.legend, l.legend.x, l.legend.y);
  switch (panel_text.key) {
    case DirectionKey::kFieldDirection:
      drawFieldWheel(&m, l.key);
      break;
    case DirectionKey::kForward:
      drawForward(&m, l.key);
      break;
    case DirectionKey::kMapAxes:
      drawMapAxes(&m, l.key, panel_text.axes_note);
      break;
    case DirectionKey::kNone:
      break;
  }
  drawScaleBarAt(&out, view, l.scale_bar.x + 6, l.scale_bar.y + l.scale_bar.h - 10,
                 l.scale_bar.w - 70);
  return out;
}

}  // namespace orfield::eval
