// The only OpenCV user of the plan area (drawing on the RGB buffer; scalars are RGB).
#include "orfield/plan/plan_picture.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <string>
#include <vector>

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

// The field colours blended with mid grey: same hue, less contrast under the lines.
void mute(observe::RgbImage* img, double weight) {
  for (std::uint8_t& v : img->rgb) {
    v = static_cast<std::uint8_t>(std::lround(weight * v + (1.0 - weight) * 128.0));
  }
}

}  // namespace

core::Status PlanPictureOptions::validate() const {
  if (scale < 1 || scale > 8) {
    return core::invalidArgument("picture scale = " + std::to_string(scale) + " must be in [1, 8]");
  }
  if (!(field_weight > 0.0 && field_weight <= 1.0)) {
    return core::invalidArgument("picture field_weight = " + std::to_string(field_weight) +
                                 " must be in (0, 1]");
  }
  return core::Status::ok();
}

core::Expected<observe::RgbImage> planPicture(const core::OrField& field,
                                              const plugin::PlanResult& result,
                                              const core::Pose2& start,
                                              const PlanPictureOptions& options) {
  ORFIELD_RETURN_IF_ERROR(options.validate());
  if (field.empty()) return core::invalidArgument("the field is empty");
  const core::GridGeometry& g = field.geometry();
  observe::RgbImage picture;
  if (options.background != nullptr) {
    if (options.background->rows != g.rows * options.scale ||
        options.background->cols != g.cols * options.scale) {
      return core::invalidArgument("the background is " + std::to_string(options.background->rows) +
                                   " x " + std::to_string(options.background->cols) +
                                   " px, not the grid times the scale");
    }
    picture = *options.background;
  } else {
    picture = observe::fieldPicture(field, 0, options.scale);
    mute(&picture, options.field_weight);
  }
  cv::Mat img(picture.rows, picture.cols, CV_8UC3, picture.rgb.data());
  const int s = options.scale;
  if (options.draw_candidates) {
    for (std::size_t i = 0; i < result.debug.candidates.size(); i += 4) {
      drawPath(img, g, result.debug.candidates[i], s, {200, 200, 200}, 1);
    }
  }
  if (options.draw_tree) {
    for (const core::Path& edge : result.debug.tree) drawPath(img, g, edge, s, {255, 255, 255}, 1);
  }
  const observe::Rgb c = options.path_colour;
  drawPath(img, g, result.path, s, {0, 0, 0}, 6);
  drawPath(img, g, result.path, s, {double(c[0]), double(c[1]), double(c[2])}, 4);
  const cv::Point p0 = toPixel(g, start.translation(), s);
  const Eigen::Vector2d tip = start.translation() + 2.0 * start.heading();
  cv::arrowedLine(img, p0, toPixel(g, tip, s), {0, 0, 0}, 4, cv::LINE_AA, 0, 0.3);
  cv::arrowedLine(img, p0, toPixel(g, tip, s), {255, 255, 0}, 2, cv::LINE_AA, 0, 0.3);
  return picture;
}

core::Status writePlanPicture(const std::filesystem::path& png, const core::OrField& field,
                              const plugin::PlanResult& result, const core::Pose2& start,
                              const PlanPictureOptions& options) {
  auto picture = planPicture(field, result, start, options);
  if (!picture) {
    return core::Status(picture.status().code(),
                        "picture " + png.string() + ": " + picture.status().message());
  }
  return observe::writePng(png, picture.value());
}

}  // namespace orfield::plan
