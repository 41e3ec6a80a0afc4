// The only OpenCV user of the plan area (drawing and PNG encoding).
#include "orfield/plan/plan_picture.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "orfield/io/atomic_file.hpp"

namespace orfield::plan {
namespace {

cv::Point toPixel(const core::GridGeometry& g, const Eigen::Vector2d& p_m, int scale) {
  const Eigen::Vector2d rc = g.toCellCoords(p_m);
  return {static_cast<int>(std::lround(rc.y() * scale)),
          static_cast<int>(std::lround(rc.x() * scale))};
}

void drawPath(cv::Mat& img, const core::GridGeometry& g, const core::Path& path, int scale,
              const cv::Scalar& colour, int thickness) {
  for (std::size_t i = 1; i < path.points.size(); ++i) {
    cv::line(img, toPixel(g, path.points[i - 1], scale), toPixel(g, path.points[i], scale), colour,
             thickness, cv::LINE_AA);
  }
}

}  // namespace

core::Status PlanPictureOptions::validate() const {
  if (scale < 1 || scale > 8) {
    return core::invalidArgument("picture scale = " + std::to_string(scale) + " must be in [1, 8]");
  }
  return core::Status::ok();
}

core::Status writePlanPicture(const std::filesystem::path& png, const core::OrField& field,
                              const plugin::PlanResult& result, const core::Pose2& start,
                              const PlanPictureOptions& options) {
  ORFIELD_RETURN_IF_ERROR(options.validate());
  if (field.empty())
    return core::invalidArgument("picture " + png.string() + ": the field is empty");
  const core::GridGeometry& g = field.geometry();
  cv::Mat hsv(g.rows, g.cols, CV_8UC3);
  for (int r = 0; r < g.rows; ++r) {
    for (int c = 0; c < g.cols; ++c) {
      const Eigen::Vector2f v = field.at({r, c});
      const float m = std::isfinite(v.x()) && std::isfinite(v.y()) ? std::min(v.norm(), 1.f) : 0.f;
      const double a = m > 0.f ? std::atan2(v.y(), v.x()) : 0.0;  // yaw, 0 = forward
      const int hue = static_cast<int>(std::lround((a + M_PI) / (2 * M_PI) * 179.0));
      hsv.at<cv::Vec3b>(r, c) = {static_cast<uchar>(hue), 160, static_cast<uchar>(40 + 120 * m)};
    }
  }
  cv::Mat img;
  cv::cvtColor(hsv, img, cv::COLOR_HSV2BGR);
  cv::resize(img, img, cv::Size(), options.scale, options.scale, cv::INTER_NEAREST);
  const int s = options.scale;
  if (options.draw_candidates) {
    for (std::size_t i = 0; i < result.debug.candidates.size(); i += 4) {
      drawPath(img, g, result.debug.candidates[i], s, {200, 200, 200}, 1);
    }
  }
  if (options.draw_tree) {
    for (const core::Path& edge : result.debug.tree) drawPath(img, g, edge, s, {255, 255, 255}, 1);
  }
  drawPath(img, g, result.path, s, {0, 0, 255}, 3);
  const cv::Point p0 = toPixel(g, start.translation(), s);
  const Eigen::Vector2d tip = start.translation() + 2.0 * start.heading();
  cv::arrowedLine(img, p0, toPixel(g, tip, s), {0, 255, 255}, 2, cv::LINE_AA, 0, 0.3);
  std::vector<uchar> bytes;
  if (!cv::imencode(".png", img, bytes)) {
    return core::ioError("picture " + png.string() + ": PNG encoding failed");
  }
  return io::writeFileAtomic(
      png, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

}  // namespace orfield::plan
