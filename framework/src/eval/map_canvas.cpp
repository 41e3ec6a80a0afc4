// Drawing with OpenCV on the RGB buffer in place (the cv::Mat wraps it; scalars are RGB).
#include "orfield/eval/map_canvas.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace orfield::eval {

namespace {

using Eigen::Vector2d;

constexpr int kShift = 4;  // sub-pixel bits for the anti-aliased drawing
constexpr double kSubPixel = 1 << kShift;

const cv::Scalar kBlack(0, 0, 0);
const cv::Scalar kWhite(255, 255, 255);

cv::Scalar scalar(observe::Rgb c) {
  return {static_cast<double>(c[0]), static_cast<double>(c[1]), static_cast<double>(c[2])};
}

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kFontScale = 0.5;
constexpr int kLineH = 20, kSampleW = 36, kPad = 8;  // legend layout [px]

cv::Mat wrap(observe::RgbImage* image) {
  return {image->rows, image->cols, CV_8UC3, image->rgb.data()};
}

cv::Point subPixel(const Vector2d& px) {
  return {static_cast<int>(std::lround(px.x() * kSubPixel)),
          static_cast<int>(std::lround(px.y() * kSubPixel))};
}

// The runs of consecutive finite points of `path`, in pixels.
std::vector<std::vector<Vector2d>> pixelRuns(const core::Path& path, const MapView& view) {
  std::vector<std::vector<Vector2d>> runs(1);
  for (const Vector2d& p : path.points) {
    if (!p.allFinite()) {
      if (!runs.back().empty()) runs.emplace_back();
      continue;
    }
    runs.back().push_back(view.toPixel(p));
  }
  if (runs.back().empty()) runs.pop_back();
  return runs;
}

void drawSolid(cv::Mat* m, const core::Path& path, const MapView& view, const cv::Scalar& colour,
               int thickness) {
  for (const auto& run : pixelRuns(path, view)) {
    if (run.size() == 1) {
      cv::circle(*m, subPixel(run.front()), static_cast<int>(thickness * kSubPixel), colour,
                 cv::FILLED, cv::LINE_AA, kShift);
      continue;
    }
    std::vector<cv::Point> pts;
    pts.reserve(run.size());
    for (const Vector2d& p : run) pts.push_back(subPixel(p));
    cv::polylines(*m, pts, false, colour, thickness, cv::LINE_AA, kShift);
  }
}

// Dashes of `on_px` separated by gaps of `off_px`, measured along the polyline in pixels.
void drawDashed(cv::Mat* m, const core::Path& path, const MapView& view, const cv::Scalar& colour,
                int thickness, double on_px, double off_px) {
  const double period = on_px + off_px;
  for (const auto& run : pixelRuns(path, view)) {
    double phase = 0.0;  // position within the current period [px]
    for (std::size_t i = 0; i + 1 < run.size(); ++i) {
      const Vector2d a = run[i], b = run[i + 1];
      const double len = (b - a).norm();
      double s = 0.0;
      while (s < len) {
        const bool on = phase < on_px;
        const double step = std::min(len - s, on ? on_px - phase : period - phase);
        if (on) {
          cv::line(*m, subPixel(a + (b - a) * (s / len)),
                   subPixel(a + (b - a) * ((s + step) / len)), colour, thickness, cv::LINE_AA,
                   kShift);
        }
        s += step;
        phase += step;
        if (phase >= period) phase -= period;
      }
    }
  }
}

// The largest 1, 2 or 5 times a power of ten not above `limit` (> 0).
double niceLength(double limit) {
  const double p = std::pow(10.0, std::floor(std::log10(limit)));
  for (double f : {5.0, 2.0, 1.0}) {
    if (f * p <= limit) return f * p;
  }
  return p;
}

std::string metresText(double m) {
  char buf[32];
  if (m >= 1.0) {
    std::snprintf(buf, sizeof(buf), "%.0f m", m);
  } else {
    std::snprintf(buf, sizeof(buf), "%g m", m);
  }
  return buf;
}

void drawSample(cv::Mat* m, const LegendEntry& e, int x, int y, int width) {
  const cv::Scalar colour = scalar(e.colour);
  if (e.style == LineStyle::kDashed) {
    for (int d = 0; d < width; d += 12) {
      cv::line(*m, {x + d, y}, {x + std::min(d + 7, width), y}, colour, 2, cv::LINE_AA);
    }
  } else if (e.style == LineStyle::kOutlined) {
    cv::line(*m, {x, y}, {x + width, y}, kBlack, 5, cv::LINE_AA);
    cv::line(*m, {x, y}, {x + width, y}, colour, 3, cv::LINE_AA);
  } else if (e.style == LineStyle::kCross) {
    const int c = x + width / 2;
    cv::line(*m, {c - 5, y - 5}, {c + 5, y + 5}, colour, 2, cv::LINE_AA);
    cv::line(*m, {c - 5, y + 5}, {c + 5, y - 5}, colour, 2, cv::LINE_AA);
  } else {
    cv::line(*m, {x, y}, {x + width, y}, colour, 3, cv::LINE_AA);
  }
}

}  // namespace

Vector2d MapView::toPixel(const Vector2d& p) const {
  return {(p.x() - x0) * scale + c0, (y1 - p.y()) * scale + r0};
}

Vector2d MapView::toMap(const Vector2d& px) const {
  return {(px.x() - c0) / scale + x0, y1 - (px.y() - r0) / scale};
}

MapView fitMapView(const Vector2d& lo, const Vector2d& hi, int width_px, double margin_m) {
  const Vector2d centre = 0.5 * (lo + hi);
  const Vector2d half =
      (0.5 * (hi - lo)).cwiseMax(Vector2d::Constant(0.5)) + Vector2d::Constant(margin_m);
  MapView view;
  view.cols = width_px;
  view.scale = width_px / (2.0 * half.x());
  const int max_rows = 4 * width_px, min_rows = 200;
  double rows = 2.0 * half.y() * view.scale;
  if (rows > max_rows) {
    view.scale = max_rows / (2.0 * half.y());  // fit the height; the width is centred
    rows = max_rows;
  }
  view.rows = std::clamp(static_cast<int>(std::ceil(rows)), min_rows, max_rows);
  view.x0 = centre.x();
  view.y1 = centre.y();
  view.c0 = 0.5 * view.cols;
  view.r0 = 0.5 * view.rows;
  return view;
}

observe::RgbImage blankPicture(const MapView& view, observe::Rgb fill) {
  observe::RgbImage image{view.rows, view.cols, {}};
  image.rgb.resize(static_cast<std::size_t>(view.rows) * static_cast<std::size_t>(view.cols) * 3);
  for (std::size_t i = 0; i < image.rgb.size(); i += 3) {
    std::copy(fill.begin(), fill.end(), image.rgb.begin() + static_cast<std::ptrdiff_t>(i));
  }
  return image;
}

void drawMapPath(observe::RgbImage* image, const MapView& view, const core::Path& path,
                 observe::Rgb colour, int thickness, LineStyle style) {
  cv::Mat m = wrap(image);
  if (style == LineStyle::kDashed) {
    drawDashed(&m, path, view, scalar(colour), thickness, 10.0, 7.0);
  } else if (style == LineStyle::kOutlined) {
    drawSolid(&m, path, view, kBlack, thickness + 2);
    drawSolid(&m, path, view, scalar(colour), thickness);
  } else {
    drawSolid(&m, path, view, scalar(colour), thickness);
  }
}

void drawMapCross(observe::RgbImage* image, const MapView& view, const Vector2d& p_m,
                  observe::Rgb colour, int size_px, int thickness) {
  if (!p_m.allFinite()) return;
  cv::Mat m = wrap(image);
  const Vector2d c = view.toPixel(p_m);
  const double h = 0.5 * size_px;
  cv::line(m, subPixel(c + Vector2d(-h, -h)), subPixel(c + Vector2d(h, h)), scalar(colour),
           thickness, cv::LINE_AA, kShift);
  cv::line(m, subPixel(c + Vector2d(-h, h)), subPixel(c + Vector2d(h, -h)), scalar(colour),
           thickness, cv::LINE_AA, kShift);
}

void drawMapArrow(observe::RgbImage* image, const MapView& view, const Vector2d& p_m, double yaw,
                  observe::Rgb colour, int length_px, int thickness) {
  if (!p_m.allFinite() || !std::isfinite(yaw)) return;
  cv::Mat m = wrap(image);
  const Vector2d a = view.toPixel(p_m);
  const Vector2d b = a + length_px * Vector2d(std::cos(yaw), -std::sin(yaw));  // rows grow down
  cv::arrowedLine(m, subPixel(a), subPixel(b), scalar(colour), thickness, cv::LINE_AA, kShift, 0.3);
}

std::array<int, 2> legendSizePx(const std::vector<LegendEntry>& entries) {
  int text_w = 0;
  for (const LegendEntry& e : entries) {
    int baseline = 0;
    text_w = std::max(text_w, cv::getTextSize(e.text, kFont, kFontScale, 1, &baseline).width);
  }
  return {3 * kPad + kSampleW + text_w, kPad + kLineH * static_cast<int>(entries.size())};
}

void drawLegend(observe::RgbImage* image, const std::vector<LegendEntry>& entries, int x_px,
                int y_px) {
  if (entries.empty()) return;
  cv::Mat m = wrap(image);
  const auto [w, h] = legendSizePx(entries);
  const cv::Rect box(x_px, y_px, w, h);
  cv::rectangle(m, box, kWhite, cv::FILLED);
  cv::rectangle(m, box, kBlack, 1);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const int y = box.y + kPad / 2 + kLineH * static_cast<int>(i) + kLineH / 2;
    const int x = box.x + kPad;
    drawSample(&m, entries[i], x, y, kSampleW);
    cv::putText(m, entries[i].text, {x + kSampleW + kPad, y + 5}, kFont, kFontScale, kBlack, 1,
                cv::LINE_AA);
  }
}

void drawTitle(observe::RgbImage* image, const std::string& text) {
  cv::Mat m = wrap(image);
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, kFont, 0.7, 2, &baseline);
  const int x = std::max(0, (image->cols - size.width) / 2);
  cv::rectangle(m, cv::Rect(x - 8, 0, size.width + 16, size.height + 16), kWhite, cv::FILLED);
  cv::putText(m, text, {x, size.height + 8}, kFont, 0.7, kBlack, 2, cv::LINE_AA);
}

void drawScaleBar(observe::RgbImage* image, const MapView& view) {
  const double visible_m = view.cols / view.scale;
  const int max_len_px = static_cast<int>(std::lround(0.25 * visible_m * view.scale));
  drawScaleBarAt(image, view, 16, view.rows - 16, std::max(1, max_len_px));
}

void drawScaleBarAt(observe::RgbImage* image, const MapView& view, int x, int y, int max_len_px) {
  if (!(view.scale > 0.0) || !std::isfinite(view.scale) || max_len_px < 1) return;
  cv::Mat m = wrap(image);
  const double len_m = niceLength(max_len_px / view.scale);
  const int len_px = std::max(1, static_cast<int>(std::lround(len_m * view.scale)));
  cv::rectangle(m, cv::Rect(x - 6, y - 28, len_px + 12 + 60, 36), kWhite, cv::FILLED);
  cv::line(m, {x, y}, {x + len_px, y}, kBlack, 2, cv::LINE_AA);
  cv::line(m, {x, y - 6}, {x, y + 4}, kBlack, 2, cv::LINE_AA);
  cv::line(m, {x + len_px, y - 6}, {x + len_px, y + 4}, kBlack, 2, cv::LINE_AA);
  cv::putText(m, metresText(len_m), {x, y - 10}, cv::FONT_HERSHEY_SIMPLEX, 0.5, kBlack, 1,
              cv::LINE_AA);
}

}  // namespace orfield::eval
