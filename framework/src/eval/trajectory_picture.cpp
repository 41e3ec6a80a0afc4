// The only file of the eval area that uses OpenCV (drawing); PNG encoding via observe::writePng.
#include "orfield/eval/trajectory_picture.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>

#include "orfield/observe/picture.hpp"

namespace orfield::eval {

namespace {

using Eigen::Vector2d;

constexpr int kShift = 4;  // sub-pixel bits for the anti-aliased drawing
constexpr double kSubPixel = 1 << kShift;

// Method colours (RGB, the image buffer is RGB): the "tab10" palette without its grey.
constexpr std::array<std::array<int, 3>, 9> kPalette = {{{31, 119, 180},
                                                         {255, 127, 14},
                                                         {44, 160, 44},
                                                         {214, 39, 40},
                                                         {148, 103, 189},
                                                         {140, 86, 75},
                                                         {227, 119, 194},
                                                         {188, 189, 34},
                                                         {23, 190, 207}}};

const cv::Scalar kBlack(0, 0, 0);
const cv::Scalar kRouteGrey(150, 150, 150);
const cv::Scalar kWhite(255, 255, 255);

cv::Scalar methodColour(std::size_t i) {
  const auto& c = kPalette[i % kPalette.size()];
  return {static_cast<double>(c[0]), static_cast<double>(c[1]), static_cast<double>(c[2])};
}

// Map frame [m] -> image [px]: col = (x - x0) s + c0, row = (y1 - y) s + r0 (y up).
struct View {
  double x0 = 0.0, y1 = 0.0, scale = 1.0, c0 = 0.0, r0 = 0.0;
  int rows = 0, cols = 0;

  Vector2d toPixel(const Vector2d& p) const {
    return {(p.x() - x0) * scale + c0, (y1 - p.y()) * scale + r0};
  }
};

cv::Point subPixel(const Vector2d& px) {
  return {static_cast<int>(std::lround(px.x() * kSubPixel)),
          static_cast<int>(std::lround(px.y() * kSubPixel))};
}

// The runs of consecutive finite points of `path`, in pixels.
std::vector<std::vector<Vector2d>> pixelRuns(const core::Path& path, const View& view) {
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

void drawSolid(cv::Mat* m, const core::Path& path, const View& view, const cv::Scalar& colour,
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
void drawDashed(cv::Mat* m, const core::Path& path, const View& view, const cv::Scalar& colour,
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

void drawLegend(cv::Mat* m, const std::vector<std::pair<std::string, cv::Scalar>>& entries,
                bool route_dashed_second) {
  const int font = cv::FONT_HERSHEY_SIMPLEX;
  const double font_scale = 0.5;
  const int line_h = 20, sample_w = 36, pad = 8;
  int text_w = 0;
  for (const auto& e : entries) {
    int baseline = 0;
    text_w = std::max(text_w, cv::getTextSize(e.first, font, font_scale, 1, &baseline).width);
  }
  const cv::Rect box(pad, pad, 3 * pad + sample_w + text_w,
                     pad + line_h * static_cast<int>(entries.size()));
  cv::rectangle(*m, box, kWhite, cv::FILLED);
  cv::rectangle(*m, box, kBlack, 1);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const int y = box.y + pad / 2 + line_h * static_cast<int>(i) + line_h / 2;
    const int x = box.x + pad;
    if (route_dashed_second && i == 1) {
      for (int d = 0; d < sample_w; d += 12) {
        cv::line(*m, {x + d, y}, {x + std::min(d + 7, sample_w), y}, entries[i].second, 2,
                 cv::LINE_AA);
      }
    } else {
      cv::line(*m, {x, y}, {x + sample_w, y}, entries[i].second, 3, cv::LINE_AA);
    }
    cv::putText(*m, entries[i].first, {x + sample_w + pad, y + 5}, font, font_scale, kBlack, 1,
                cv::LINE_AA);
  }
}

void drawScaleBar(cv::Mat* m, const View& view) {
  const double visible_m = view.cols / view.scale;
  const double len_m = niceLength(0.25 * visible_m);
  const int len_px = std::max(1, static_cast<int>(std::lround(len_m * view.scale)));
  const int x = 16, y = view.rows - 16;
  cv::rectangle(*m, cv::Rect(x - 6, y - 28, len_px + 12 + 60, 36), kWhite, cv::FILLED);
  cv::line(*m, {x, y}, {x + len_px, y}, kBlack, 2, cv::LINE_AA);
  cv::line(*m, {x, y - 6}, {x, y + 4}, kBlack, 2, cv::LINE_AA);
  cv::line(*m, {x + len_px, y - 6}, {x + len_px, y + 4}, kBlack, 2, cv::LINE_AA);
  cv::putText(*m, metresText(len_m), {x, y - 10}, cv::FONT_HERSHEY_SIMPLEX, 0.5, kBlack, 1,
              cv::LINE_AA);
}

}  // namespace

core::Status TrajectoryPictureOptions::validate() const {
  if (width_px < 200 || width_px > 10000) {
    return core::invalidArgument("width_px = " + std::to_string(width_px) +
                                 " must be in [200, 10000]");
  }
  if (!(margin_m >= 0.0) || !std::isfinite(margin_m)) {
    return core::invalidArgument("margin_m = " + std::to_string(margin_m) +
                                 " must be finite and >= 0");
  }
  return core::Status::ok();
}

core::Status writeTrajectoryPicture(const std::filesystem::path& png,
                                    const core::Path& ground_truth_map, const core::Path& route_map,
                                    const std::vector<TrajectoryLayer>& methods,
                                    const TrajectoryPictureOptions& options) {
  const std::string where = "writeTrajectoryPicture " + png.string() + ": ";
  if (core::Status s = options.validate(); !s.isOk()) {
    return core::invalidArgument(where + s.message());
  }
  const auto has_finite = [](const core::Path& p) {
    return std::any_of(p.points.begin(), p.points.end(),
                       [](const Vector2d& q) { return q.allFinite(); });
  };
  if (!has_finite(ground_truth_map)) {
    return core::invalidArgument(where + "the ground-truth trajectory has no finite point");
  }

  // Extent of every finite point.
  Vector2d lo = Vector2d::Constant(std::numeric_limits<double>::infinity());
  Vector2d hi = -lo;
  const auto extend = [&](const core::Path& p) {
    for (const Vector2d& q : p.points) {
      if (!q.allFinite()) continue;
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
    }
  };
  extend(ground_truth_map);
  extend(route_map);
  for (const TrajectoryLayer& layer : methods) extend(layer.path_map);
  // At least 1 m either way, so that a single point or a straight line still has a scale.
  const Vector2d centre = 0.5 * (lo + hi);
  const Vector2d half =
      (0.5 * (hi - lo)).cwiseMax(Vector2d::Constant(0.5)) + Vector2d::Constant(options.margin_m);

  View view;
  view.cols = options.width_px;
  view.scale = options.width_px / (2.0 * half.x());
  const int max_rows = 4 * options.width_px, min_rows = 200;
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

  observe::RgbImage image{
      view.rows, view.cols,
      std::vector<std::uint8_t>(
          static_cast<std::size_t>(view.rows) * static_cast<std::size_t>(view.cols) * 3, 255)};
  cv::Mat m(image.rows, image.cols, CV_8UC3, image.rgb.data());

  drawDashed(&m, route_map, view, kRouteGrey, 2, 10.0, 7.0);
  drawSolid(&m, ground_truth_map, view, kBlack, 2);
  for (std::size_t i = 0; i < methods.size(); ++i) {
    drawSolid(&m, methods[i].path_map, view, methodColour(i), 2);
  }

  std::vector<std::pair<std::string, cv::Scalar>> legend = {{"ground truth", kBlack},
                                                            {"OSM route", kRouteGrey}};
  for (std::size_t i = 0; i < methods.size(); ++i) {
    legend.emplace_back(methods[i].name, methodColour(i));
  }
  drawLegend(&m, legend, true);
  drawScaleBar(&m, view);

  return observe::writePng(png, image);
}

}  // namespace orfield::eval
