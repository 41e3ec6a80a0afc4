// Draws with the map canvas (eval/map_canvas.hpp) and composes the key strip
// (eval/panel_picture.hpp); PNG encoding via observe::writePng.
#include "orfield/eval/trajectory_picture.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "orfield/eval/panel_picture.hpp"

namespace orfield::eval {

namespace {

using Eigen::Vector2d;

const observe::Rgb kBlack = {0, 0, 0};
const observe::Rgb kRouteGrey = {150, 150, 150};
const observe::Rgb kWhite = {255, 255, 255};

bool hasFinite(const core::Path& p) {
  return std::any_of(p.points.begin(), p.points.end(),
                     [](const Vector2d& q) { return q.allFinite(); });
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

MapView trajectoryFrame(const core::Path& ground_truth_map,
                        const std::vector<TrajectoryLayer>& methods,
                        const TrajectoryPictureOptions& options) {
  Vector2d lo = Vector2d::Constant(std::numeric_limits<double>::infinity());
  Vector2d hi = -lo;
  for (const Vector2d& q : ground_truth_map.points) {
    if (!q.allFinite()) continue;
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  if (!lo.allFinite()) lo = hi = Vector2d::Zero();
  const Vector2d reach_lo = lo - Vector2d::Constant(kMethodReachM);
  const Vector2d reach_hi = hi + Vector2d::Constant(kMethodReachM);
  for (const TrajectoryLayer& layer : methods) {
    for (const Vector2d& q : layer.path_map.points) {
      if (!q.allFinite() || (q.array() < reach_lo.array()).any() ||
          (q.array() > reach_hi.array()).any()) {
        continue;
      }
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
    }
  }
  return fitMapView(lo, hi, options.width_px, options.margin_m);
}

core::Status writeTrajectoryPicture(const std::filesystem::path& png,
                                    const core::Path& ground_truth_map, const core::Path& route_map,
                                    const std::vector<TrajectoryLayer>& methods,
                                    const TrajectoryPictureOptions& options) {
  const std::string where = "writeTrajectoryPicture " + png.string() + ": ";
  if (core::Status s = options.validate(); !s.isOk()) {
    return core::invalidArgument(where + s.message());
  }
  if (!hasFinite(ground_truth_map)) {
    return core::invalidArgument(where + "the ground-truth trajectory has no finite point");
  }
  const MapView view = trajectoryFrame(ground_truth_map, methods, options);
  observe::RgbImage image = blankPicture(view, kWhite);
  drawMapPath(&image, view, route_map, kRouteGrey, 2, LineStyle::kDashed);
  drawMapPath(&image, view, ground_truth_map, kBlack, 3);
  for (const TrajectoryLayer& layer : methods)
    drawMapPath(&image, view, layer.path_map, layer.colour, 2);

  PanelText text;
  text.title = options.title.empty() ? "fused trajectories" : options.title;
  text.legend = {{"ground truth (driven)", kBlack, LineStyle::kSolid},
                 {"OSM route", kRouteGrey, LineStyle::kDashed}};
  for (const TrajectoryLayer& layer : methods) {
    text.legend.push_back({layer.name, layer.colour, LineStyle::kSolid});
  }
  text.key = DirectionKey::kMapAxes;
  text.axes_note = options.axes_note;
  return observe::writePng(png, composePanel(image, view, text));
}

}  // namespace orfield::eval
