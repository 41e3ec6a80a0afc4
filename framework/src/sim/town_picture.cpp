// town.png: the only OpenCV user of the simulator.
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "orfield/sim/recorder.hpp"

namespace orfield::sim {

core::Expected<std::string> renderTownPng(const Town& town, const geo::RoadGraph& noisy,
                                          const core::Path& route,
                                          const std::vector<core::Pose2>& driven) {
  if (town.raster_w <= 0 || town.raster_h <= 0)
    return core::invalidArgument("renderTownPng: empty town");
  cv::Mat img(town.raster_h, town.raster_w, CV_8UC3);
  for (int r = 0; r < town.raster_h; ++r) {
    // Row 0 of the image is north (the largest y).
    const int src = town.raster_h - 1 - r;
    for (int c = 0; c < town.raster_w; ++c) {
      const std::size_t k = static_cast<std::size_t>(src) * town.raster_w + c;
      cv::Vec3b col(90, 140, 90);  // terrain (BGR)
      switch (town.ground_label[k]) {
        case label::kRoad:
          col = {70, 70, 70};
          break;
        case label::kParking:
          col = {110, 100, 100};
          break;
        case label::kSidewalk:
          col = {170, 170, 170};
          break;
        default:
          break;
      }
      if (town.occupied[k]) col = {60, 90, 160};  // buildings
      img.at<cv::Vec3b>(r, c) = col;
    }
  }
  const double cell = town.params.ground_cell_m;
  auto px = [&](const Eigen::Vector2d& p) {
    return cv::Point(static_cast<int>((p.x() - town.raster_origin.x()) / cell),
                     town.raster_h - 1 - static_cast<int>((p.y() - town.raster_origin.y()) / cell));
  };
  for (const auto& w : noisy.ways) {
    for (std::size_t i = 0; i + 1 < w.nodes.size(); ++i) {
      cv::line(img, px(noisy.nodes[w.nodes[i]].xy), px(noisy.nodes[w.nodes[i + 1]].xy),
               {40, 40, 220}, 1, cv::LINE_AA);
    }
  }
  for (std::size_t i = 0; i + 1 < route.size(); ++i) {
    cv::line(img, px(route.points[i]), px(route.points[i + 1]), {220, 120, 30}, 2, cv::LINE_AA);
  }
  for (std::size_t i = 0; i + 1 < driven.size(); ++i) {
    cv::line(img, px(driven[i].translation()), px(driven[i + 1].translation()), {40, 220, 40}, 2,
             cv::LINE_AA);
  }
  std::vector<uchar> buf;
  if (!cv::imencode(".png", img, buf))
    return core::internalError("renderTownPng: PNG encoding failed");
  return std::string(buf.begin(), buf.end());
}

}  // namespace orfield::sim
