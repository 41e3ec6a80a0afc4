// Draws with the map canvas (eval/map_canvas.hpp); PNG encoding via observe::writePng.
#include "orfield/eval/trajectory_picture.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>

#include "orfield/eval/map_canvas.hpp"
#include "orfield/observe/picture.hpp"

namespace orfield::eval {

namespace {

using Eigen::Vector2d;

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

const observe::Rgb kBlack = {0, 0, 0};
const observe::Rgb kRouteGrey = {150, 150, 150};
const observe::Rgb kWhite = {255, 255, 255};

observe::Rgb methodColour(std::size_t i) {
  const auto& c = kPalette[i % kPalette.size()];
  return {static_cast<std::uint8_t>(c[0]), static_cast<std::uint8_t>(c[1]),
          static_cast<std::uint8_t>(c[2])};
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
  const MapView view = fitMapView(lo, hi, options.width_px, options.margin_m);
  observe::RgbImage image = blankPicture(view, kWhite);

  drawMapPath(&image, view, route_map, kRouteGrey, 2, LineStyle::kDashed);
  drawMapPath(&image, view, ground_truth_map, kBlack, 2);
  for (std::size_t i = 0; i < methods.size(); ++i) {
    drawMapPath(&image, view, methods[i].path_map, methodColour(i), 2);
  }

  std::vector<LegendEntry> legend = {{"ground truth", kBlack, LineStyle::kSolid},
                                     {"OSM route", kRouteGrey, LineStyle::kDashed}};
  for (std::size_t i = 0; i < methods.size(); ++i) {
    legend.push_back({methods[i].name, methodColour(i), LineStyle::kSolid});
  }
  drawLegend(&image, legend);
  drawScaleBar(&image, view);

  return observe::writePng(png, image);
}

}  // namespace orfield::eval
