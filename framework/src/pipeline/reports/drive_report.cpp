// The drive report: pictures with the map canvas (eval/map_canvas.hpp) and, for the Coverage(r)
// plot's axes, OpenCV directly; summary.md as text.
#include "orfield/pipeline/reports/drive_report.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <sstream>

#include "orfield/eval/coverage.hpp"
#include "orfield/eval/map_canvas.hpp"
#include "orfield/io/atomic_file.hpp"
#include "orfield/observe/picture.hpp"
#include "orfield/pipeline/reports/method_style.hpp"

#include "../records/numbers.hpp"

namespace orfield::pipeline {
namespace {

using Eigen::Vector2d;
using Records = std::vector<const DriveRecord*>;

const observe::Rgb kWhite = {255, 255, 255};
const observe::Rgb kBlack = {0, 0, 0};
const observe::Rgb kPlain = {64, 64, 64};      // map background without a town raster
const observe::Rgb kRouteRed = {255, 40, 40};  // the OSM route, dashed
const observe::Rgb kStartYellow = {255, 215, 0};
const cv::Scalar kGridGrey(225, 225, 225);

bool ran(const DriveRecord& r) { return r.status != "failed"; }

// The methods of the report in colour order: info.methods, then unlisted ones as they appear.
std::vector<std::string> methodOrder(const std::vector<DriveRecord>& records,
                                     const DriveReportInfo& info) {
  std::vector<std::string> methods = info.methods;
  for (const DriveRecord& r : records) {
    if (std::find(methods.begin(), methods.end(), r.method) == methods.end()) {
      methods.push_back(r.method);
    }
  }
  return methods;
}

std::vector<std::string> sceneOrder(const std::vector<DriveRecord>& records) {
  std::vector<std::string> scenes;
  for (const DriveRecord& r : records) {
    if (std::find(scenes.begin(), scenes.end(), r.scene) == scenes.end()) {
      scenes.push_back(r.scene);
    }
  }
  return scenes;
}

Records select(const std::vector<DriveRecord>& records, const std::string& scene,
               const std::string& method) {
  Records out;
  for (const DriveRecord& r : records) {
    if (r.scene == scene && (method.empty() || r.method == method)) out.push_back(&r);
  }
  return out;
}

// What summary.md and the plot show of one method on one scene (drives that ran only).
struct MethodStats {
  int drives = 0, failed = 0;
  std::array<double, 4> coverage{};  // mean, in [0, 1]
  double interventions = 0.0;        // mean per drive
  std::map<std::string, int> by_cause;
  int cycles = 0, late_cycles = 0;
  double cycle_median_ms = std::numeric_limits<double>::quiet_NaN();  // median of the medians
  double cycle_max_ms = std::numeric_limits<double>::quiet_NaN();
  double distance_m = 0.0, duration_s = 0.0;  // totals
  std::vector<double> curve;                  // mean Coverage(r); empty without a full curve
};

void addCurve(const DriveRecord& r, std::vector<double>* sum, int* n) {
  if (r.coverage_curve.empty()) return;
  if (sum->empty()) sum->assign(r.coverage_curve.size(), 0.0);
  if (r.coverage_curve.size() != sum->size()) return;
  for (std::size_t i = 0; i < sum->size(); ++i) (*sum)[i] += r.coverage_curve[i];
  ++*n;
}

MethodStats statsOf(const Records& records) {
  MethodStats s;
  std::vector<double> medians, curve_sum;
  int curve_n = 0;
  for (const char* cause : kInterventionCauses) s.by_cause[cause] = 0;
  for (const DriveRecord* r : records) {
    if (!ran(*r)) {
      ++s.failed;
      continue;
    }
    ++s.drives;
    for (std::size_t i = 0; i < s.coverage.size(); ++i) s.coverage[i] += r->coverage[i];
    s.interventions += r->interventionCount();
    for (const auto& [cause, n] : r->interventions) s.by_cause[cause] += n;
    s.cycles += r->cycles;
    s.late_cycles += r->late_cycles;
    medians.push_back(r->cycle_median_ms);
    s.cycle_max_ms =
        std::isnan(s.cycle_max_ms) ? r->cycle_max_ms : std::max(s.cycle_max_ms, r->cycle_max_ms);
    s.distance_m += r->distance_m;
    s.duration_s += r->duration_s;
    addCurve(*r, &curve_sum, &curve_n);
  }
  if (s.drives > 0) {
    for (double& c : s.coverage) c /= s.drives;
    s.interventions /= s.drives;
  }
  s.cycle_median_ms = median(medians);
  if (curve_n > 0) {
    for (double& c : curve_sum) c /= curve_n;
    s.curve = curve_sum;
  }
  return s;
}

// ---- coverage_<scene>.png -------------------------------------------------------------------

constexpr int kPlotW = 900, kPlotH = 600;
constexpr int kLeft = 90, kRight = 870, kTop = 60, kBottom = 530;  // plot area [px]
constexpr double kRMin = 2.0, kRMax = 5.0;

cv::Point plotPoint(double r_m, double coverage) {
  const double x = kLeft + (r_m - kRMin) / (kRMax - kRMin) * (kRight - kLeft);
  const double y = kBottom - std::clamp(coverage, 0.0, 1.0) * (kBottom - kTop);
  return {static_cast<int>(std::lround(x)), static_cast<int>(std::lround(y))};
}

void putCentred(cv::Mat* m, const std::string& text, cv::Point centre, double scale) {
  int baseline = 0;
  const cv::Size s = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &baseline);
  cv::putText(*m, text, {centre.x - s.width / 2, centre.y + s.height / 2}, cv::FONT_HERSHEY_SIMPLEX,
              scale, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
}

// Text turned a quarter counter-clockwise (a y-axis label), centred on `centre`.
void putVertical(cv::Mat* m, const std::string& text, cv::Point centre, double scale) {
  int baseline = 0;
  const cv::Size s = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &baseline);
  cv::Mat t(s.height + baseline + 4, s.width + 4, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::putText(t, text, {2, s.height + 2}, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(0, 0, 0), 1,
              cv::LINE_AA);
  cv::Mat turned;
  cv::rotate(t, turned, cv::ROTATE_90_COUNTERCLOCKWISE);
  turned.copyTo((*m)(
      cv::Rect(centre.x - turned.cols / 2, centre.y - turned.rows / 2, turned.cols, turned.rows)));
}

void drawAxes(cv::Mat* m) {
  for (int pct = 0; pct <= 100; pct += 10) {
    const cv::Point p = plotPoint(kRMin, pct / 100.0);
    cv::line(*m, p, {kRight, p.y}, kGridGrey, 1);
    cv::line(*m, {kLeft - 6, p.y}, p, cv::Scalar(0, 0, 0), 1);
    putCentred(m, std::to_string(pct), {kLeft - 24, p.y}, 0.45);
  }
  for (int k = 0; k <= 6; ++k) {
    const double r = kRMin + 0.5 * k;
    const cv::Point p = plotPoint(r, 0.0);
    cv::line(*m, {p.x, kTop}, p, kGridGrey, 1);
    cv::line(*m, p, {p.x, kBottom + 6}, cv::Scalar(0, 0, 0), 1);
    putCentred(m, fixedOrDash(r, 1), {p.x, kBottom + 20}, 0.45);
  }
  cv::rectangle(*m, cv::Rect(kLeft, kTop, kRight - kLeft, kBottom - kTop), cv::Scalar(0, 0, 0), 1);
  putCentred(m, "r [m]", {(kLeft + kRight) / 2, kBottom + 48}, 0.6);
  putVertical(m, "Coverage [%]", {24, (kTop + kBottom) / 2}, 0.6);
}

core::Status writeCoveragePicture(const std::filesystem::path& png, const std::string& scene,
                                  const std::vector<DriveRecord>& records,
                                  const std::vector<std::string>& methods) {
  observe::RgbImage image{kPlotH, kPlotW, std::vector<std::uint8_t>(kPlotW * kPlotH * 3, 255)};
  cv::Mat m(image.rows, image.cols, CV_8UC3, image.rgb.data());
  drawAxes(&m);
  const auto radii = eval::coverageRadii(kRMin, kRMax, 0.1);
  std::vector<eval::LegendEntry> legend;
  for (std::size_t i = 0; i < methods.size(); ++i) {
    const Records mine = select(records, scene, methods[i]);
    if (mine.empty()) continue;
    const MethodStats s = statsOf(mine);
    const observe::Rgb c = methodColour(i);
    legend.push_back(
        {methods[i] + " (" + std::to_string(s.drives) + " drives)", c, eval::LineStyle::kSolid});
    if (!radii || s.curve.size() != radii->size()) continue;
    std::vector<cv::Point> pts;
    for (std::size_t k = 0; k < s.curve.size(); ++k)
      pts.push_back(plotPoint((*radii)[k], s.curve[k]));
    cv::polylines(m, pts, false, cv::Scalar(c[0], c[1], c[2]), 2, cv::LINE_AA);
  }
  const auto [w, h] = eval::legendSizePx(legend);
  eval::drawLegend(&image, legend, kRight - w - 10, kBottom - h - 10);
  eval::drawTitle(&image, "Coverage(r), scene " + scene + " (mean over each method's drives)");
  return observe::writePng(png, image);
}

// ---- map_<scene>.png ------------------------------------------------------------------------

void paintBackground(observe::RgbImage* image, const eval::MapView& view,
                     const SceneBackground& bg) {
  for (int row = 0; row < image->rows; ++row) {
    for (int col = 0; col < image->cols; ++col) {
      const Vector2d p = view.toMap({col + 0.5, row + 0.5});
      const auto c = static_cast<int>(std::floor((p.x() - bg.origin_m.x()) / bg.cell_m));
      const auto r = static_cast<int>(std::floor((p.y() - bg.origin_m.y()) / bg.cell_m));
      if (c < 0 || r < 0 || c >= bg.width || r >= bg.height) continue;
      const std::size_t from = (static_cast<std::size_t>(r) * bg.width + c) * 3;
      const std::size_t to = (static_cast<std::size_t>(row) * image->cols + col) * 3;
      std::copy_n(bg.rgb.begin() + static_cast<std::ptrdiff_t>(from), 3,
                  image->rgb.begin() + static_cast<std::ptrdiff_t>(to));
    }
  }
}

// The start pose of a drive: its first driven point and the direction to the first one 1 m on.
bool startPose(const core::Path& path, Vector2d* p, double* yaw) {
  if (path.empty() || !path.points.front().allFinite()) return false;
  *p = path.points.front();
  for (const Vector2d& q : path.points) {
    if (q.allFinite() && (q - *p).norm() >= 1.0) {
      *yaw = std::atan2(q.y() - p->y(), q.x() - p->x());
      return true;
    }
  }
  return false;
}

// The drives of the scene's first start that ran (or failed, when none ran), by method index.
Records firstStartDrives(const Records& scene, int* start) {
  *start = std::numeric_limits<int>::max();
  for (const DriveRecord* r : scene) {
    if (ran(*r)) *start = std::min(*start, r->start);
  }
  if (*start == std::numeric_limits<int>::max()) {
    for (const DriveRecord* r : scene) *start = std::min(*start, r->start);
  }
  Records out;
  for (const DriveRecord* r : scene) {
    if (r->start == *start) out.push_back(r);
  }
  return out;
}

const DriveRecord* withPath(const Records& records, core::Path DriveRecord::*path) {
  for (const DriveRecord* r : records) {
    if (!(r->*path).empty()) return r;
  }
  return nullptr;
}

eval::MapView mapView(const std::vector<const core::Path*>& paths) {
  Vector2d lo = Vector2d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const core::Path* path : paths) {
    for (const Vector2d& q : path->points) {
      if (!q.allFinite()) continue;
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
    }
  }
  if (!lo.allFinite()) lo = hi = Vector2d::Zero();
  return eval::fitMapView(lo, hi, 1200, 15.0);
}

void drawDrives(observe::RgbImage* image, const eval::MapView& view, const Records& drives,
                const std::vector<std::string>& methods, std::vector<eval::LegendEntry>* legend,
                int start) {
  for (std::size_t i = 0; i < methods.size(); ++i) {
    for (const DriveRecord* r : drives) {
      if (r->method != methods[i]) continue;
      const observe::Rgb c = methodColour(i);
      eval::drawMapPath(image, view, r->driven, c, 2);
      for (const core::Intervention& e : r->events) {
        eval::drawMapCross(image, view, e.position_m, kBlack, 14, 5);
        eval::drawMapCross(image, view, e.position_m, c, 14, 2);
      }
      legend->push_back({methods[i] + " (start " + std::to_string(start) + ", " +
                             std::to_string(r->interventionCount()) + " interventions)",
                         c, eval::LineStyle::kSolid});
    }
  }
}

core::Status writeMapPicture(const std::filesystem::path& png, const std::string& scene,
                             const std::vector<DriveRecord>& records,
                             const std::vector<std::string>& methods,
                             const SceneBackground* background) {
  const Records all = select(records, scene, "");
  int start = 0;
  const Records drives = firstStartDrives(all, &start);
  const DriveRecord* ref = withPath(all, &DriveRecord::reference);
  const DriveRecord* route = withPath(drives, &DriveRecord::route);
  if (!route) route = withPath(all, &DriveRecord::route);
  const core::Path none;
  const core::Path& reference_path = ref ? ref->reference : none;
  const core::Path& route_path = route ? route->route : none;
  std::vector<const core::Path*> extent = {&reference_path, &route_path};
  for (const DriveRecord* r : drives) extent.push_back(&r->driven);
  const eval::MapView view = mapView(extent);

  observe::RgbImage image = eval::blankPicture(view, kPlain);
  if (background) paintBackground(&image, view, *background);
  eval::drawMapPath(&image, view, route_path, kRouteRed, 2, eval::LineStyle::kDashed);
  eval::drawMapPath(&image, view, reference_path, kWhite, 2, eval::LineStyle::kOutlined);
  std::vector<eval::LegendEntry> legend = {
      {"reference (manual drive)", kWhite, eval::LineStyle::kOutlined},
      {"OSM route", kRouteRed, eval::LineStyle::kDashed}};
  drawDrives(&image, view, drives, methods, &legend, start);
  legend.push_back({"intervention (method's colour)", kBlack, eval::LineStyle::kCross});
  Vector2d p;
  double yaw = 0.0;
  const core::Path& first = drives.empty() ? reference_path : drives.front()->driven;
  if (startPose(first, &p, &yaw) || startPose(reference_path, &p, &yaw)) {
    eval::drawMapArrow(&image, view, p, yaw, kBlack, 40, 6);
    eval::drawMapArrow(&image, view, p, yaw, kStartYellow, 40, 3);
    legend.push_back({"start pose", kStartYellow, eval::LineStyle::kOutlined});
  }
  eval::drawLegend(&image, legend, 8, 40);
  eval::drawScaleBar(&image, view);
  eval::drawTitle(&image, "scene " + scene + ": drives from start " + std::to_string(start));
  return observe::writePng(png, image);
}

// ---- summary.md -----------------------------------------------------------------------------

void coverageTable(std::ostringstream& md, const std::vector<DriveRecord>& records,
                   const std::string& scene, const std::vector<std::string>& methods) {
  md << "| method | drives | Coverage 2 m [%] | Coverage 3 m [%] | Coverage 4 m [%] | "
        "Coverage 5 m [%] | Interventions / drive |\n|---|---|---|---|---|---|---|\n";
  for (const std::string& method : methods) {
    const Records mine = select(records, scene, method);
    if (mine.empty()) continue;
    const MethodStats s = statsOf(mine);
    md << "| " << method << " | " << s.drives;
    for (double c : s.coverage) md << " | " << (s.drives > 0 ? fixedOrDash(100.0 * c, 1) : "-");
    md << " | " << (s.drives > 0 ? fixedOrDash(s.interventions, 2) : "-") << " |\n";
  }
}

void causeAndTimingTables(std::ostringstream& md, const std::vector<DriveRecord>& records,
                          const std::vector<std::string>& scenes,
                          const std::vector<std::string>& methods) {
  md << "\n## Interventions by cause (totals over the drives)\n\n| scene | method";
  for (const char* cause : kInterventionCauses) md << " | " << cause;
  md << " | total |\n|";
  for (std::size_t k = 0; k < kInterventionCauses.size() + 3; ++k) md << "---|";
  md << "\n";
  std::ostringstream timing;
  timing << "\n## Planning cycles\n\nCycle = observation + field + plan; late = over the 100 ms "
            "budget. The median is the median of the drives' medians.\n\n"
            "| scene | method | cycles | late cycles | late [%] | cycle median [ms] | cycle max "
            "[ms] | distance [m] | duration [s] |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const std::string& scene : scenes) {
    for (const std::string& method : methods) {
      const Records mine = select(records, scene, method);
      if (mine.empty()) continue;
      const MethodStats s = statsOf(mine);
      md << "| " << scene << " | " << method;
      int total = 0;
      for (const char* cause : kInterventionCauses) {
        md << " | " << s.by_cause.at(cause);
        total += s.by_cause.at(cause);
      }
      md << " | " << total << " |\n";
      timing << "| " << scene << " | " << method << " | " << s.cycles << " | " << s.late_cycles
             << " | " << (s.cycles > 0 ? fixedOrDash(100.0 * s.late_cycles / s.cycles, 1) : "-")
             << " | " << fixedOrDash(s.cycle_median_ms, 1) << " | "
             << fixedOrDash(s.cycle_max_ms, 1) << " | " << fixedOrDash(s.distance_m, 1) << " | "
             << fixedOrDash(s.duration_s, 1) << " |\n";
    }
  }
  md << timing.str();
}

void failedList(std::ostringstream& md, const std::vector<DriveRecord>& records) {
  md << "\n## Failed drives\n\n";
  int n = 0;
  for (const DriveRecord& r : records) {
    if (ran(r)) continue;
    ++n;
    std::string message = r.message;
    std::replace(message.begin(), message.end(), '\n', ' ');
    md << "* " << r.method << ", scene " << r.scene << ", start " << r.start << ": " << message
       << "\n";
  }
  if (n == 0) md << "None.\n";
}

std::string summaryMarkdown(const std::vector<DriveRecord>& records, const DriveReportInfo& info,
                            const std::vector<std::string>& scenes,
                            const std::vector<std::string>& methods) {
  const auto failed =
      std::count_if(records.begin(), records.end(), [](const DriveRecord& r) { return !ran(r); });
  std::ostringstream md;
  md << "# Drive " << info.name << "\n\nMode: " << info.realtime_mode << "; time limit "
     << fixedOrDash(info.time_limit_s, 0) << " s per drive.\n\nDrives: " << records.size() << " ("
     << records.size() - static_cast<std::size_t>(failed) << " ran, " << failed
     << " failed). Coverage and Interventions are means over the drives that ran (the paper's "
        "bar chart).\n";
  for (const std::string& scene : scenes) {
    const std::string safe = fileSafe(scene);
    md << "\n## Scene " << scene << "\n\n";
    coverageTable(md, records, scene, methods);
    md << "\n[Coverage(r)](coverage_" << safe << ".png) · [map](map_" << safe << ".png)\n\n"
       << "![Coverage(r) of " << scene << "](coverage_" << safe << ".png)\n\n"
       << "![map of " << scene << "](map_" << safe << ".png)\n";
  }
  causeAndTimingTables(md, records, scenes, methods);
  failedList(md, records);
  return md.str();
}

core::Status checkBackgrounds(const DriveReportInfo& info) {
  for (const auto& [scene, bg] : info.backgrounds) {
    const auto expected = static_cast<std::size_t>(std::max(bg.width, 0)) *
                          static_cast<std::size_t>(std::max(bg.height, 0)) * 3;
    if (bg.width <= 0 || bg.height <= 0 || bg.rgb.size() != expected || !(bg.cell_m > 0.0) ||
        !bg.origin_m.allFinite()) {
      return core::invalidArgument("writeDriveReport: the background of scene " + scene +
                                   " is not a " + std::to_string(bg.width) + " x " +
                                   std::to_string(bg.height) + " RGB raster with cell_m > 0");
    }
  }
  return core::Status::ok();
}

}  // namespace

core::Status writeDriveReport(const std::filesystem::path& dir,
                              const std::vector<DriveRecord>& records,
                              const DriveReportInfo& info) {
  ORFIELD_RETURN_IF_ERROR(checkBackgrounds(info));
  const std::vector<std::string> methods = methodOrder(records, info);
  const std::vector<std::string> scenes = sceneOrder(records);
  for (const std::string& scene : scenes) {
    const std::string safe = fileSafe(scene);
    ORFIELD_RETURN_IF_ERROR(
        writeCoveragePicture(dir / ("coverage_" + safe + ".png"), scene, records, methods));
    const auto bg = info.backgrounds.find(scene);
    ORFIELD_RETURN_IF_ERROR(writeMapPicture(dir / ("map_" + safe + ".png"), scene, records, methods,
                                            bg == info.backgrounds.end() ? nullptr : &bg->second));
  }
  return io::writeFileAtomic(dir / "summary.md", summaryMarkdown(records, info, scenes, methods));
}

}  // namespace orfield::pipeline
