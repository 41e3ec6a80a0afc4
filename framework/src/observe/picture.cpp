// The only file of the observe area that uses OpenCV (drawing and PNG encoding).
#include "orfield/observe/picture.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

#include "orfield/io/atomic_file.hpp"

namespace orfield::observe {

namespace {

std::uint8_t toByte(float v) {
  return static_cast<std::uint8_t>(std::clamp(v, 0.f, 1.f) * 255.f + 0.5f);
}

cv::Mat wrap(RgbImage* image) {
  return cv::Mat(image->rows, image->cols, CV_8UC3, image->rgb.data());
}

}  // namespace

RgbImage bevPicture(const core::Grid<std::array<float, 3>>& bev) {
  RgbImage img{bev.rows(), bev.cols(), std::vector<std::uint8_t>(bev.size() * 3)};
  for (std::size_t k = 0; k < bev.size(); ++k) {
    for (int c = 0; c < 3; ++c) img.rgb[3 * k + c] = toByte(bev.data()[k][c]);
  }
  return img;
}

RgbImage maskPicture(const core::Grid<std::uint8_t>& mask, Rgb on, Rgb off) {
  RgbImage img{mask.rows(), mask.cols(), std::vector<std::uint8_t>(mask.size() * 3)};
  for (std::size_t k = 0; k < mask.size(); ++k) {
    const Rgb& c = mask.data()[k] ? on : off;
    std::copy(c.begin(), c.end(), img.rgb.begin() + 3 * k);
  }
  return img;
}

Rgb directionColour(const Eigen::Vector2f& v) {
  if (!v.allFinite()) return {0, 0, 0};
  const float a = std::atan2(v.y(), v.x());  // 0 = forward, counter-clockwise
  const float turns = (a < 0 ? a + 2.f * static_cast<float>(M_PI) : a) /
                      (2.f * static_cast<float>(M_PI));  // [0, 1]
  // HSV with full saturation: hue in sixths, value = strength.
  const float h6 = std::min(turns, 0.99999f) * 6.f;
  const int sector = static_cast<int>(h6);
  const float f = h6 - static_cast<float>(sector);
  const float value = std::clamp(v.norm(), 0.f, 1.f);
  const float up = f, down = 1.f - f;
  float r = 1.f, g = up, b = 0.f;
  switch (sector) {
    case 1:
      r = down, g = 1.f, b = 0.f;
      break;
    case 2:
      r = 0.f, g = 1.f, b = up;
      break;
    case 3:
      r = 0.f, g = down, b = 1.f;
      break;
    case 4:
      r = up, g = 0.f, b = 1.f;
      break;
    case 5:
      r = 1.f, g = 0.f, b = down;
      break;
    default:
      break;
  }
  return {toByte(r * value), toByte(g * value), toByte(b * value)};
}

RgbImage upscale(const RgbImage& image, int factor) {
  if (factor <= 1 || image.rows <= 0 || image.cols <= 0) return image;
  RgbImage out{image.rows * factor, image.cols * factor, {}};
  out.rgb.resize(static_cast<std::size_t>(out.rows) * out.cols * 3);
  cv::Mat src(image.rows, image.cols, CV_8UC3, const_cast<std::uint8_t*>(image.rgb.data()));
  cv::Mat dst = wrap(&out);
  cv::resize(src, dst, dst.size(), 0, 0, cv::INTER_NEAREST);
  return out;
}

RgbImage fieldPicture(const core::OrField& field, int arrow_step, int scale) {
  const core::GridGeometry& g = field.geometry();
  RgbImage cells{g.rows, g.cols, std::vector<std::uint8_t>(g.cellCount() * 3)};
  for (int r = 0; r < g.rows; ++r) {
    for (int c = 0; c < g.cols; ++c) {
      const Rgb colour = directionColour(field.at({r, c}));
      std::copy(colour.begin(), colour.end(),
                cells.rgb.begin() + 3 * (static_cast<std::ptrdiff_t>(r) * g.cols + c));
    }
  }
  const int s = std::clamp(scale, 1, 8);
  RgbImage img = upscale(cells, s);
  cv::Mat rgb = wrap(&img);
  if (arrow_step > 0) {
    for (int r = arrow_step / 2; r < g.rows; r += arrow_step) {
      for (int c = arrow_step / 2; c < g.cols; c += arrow_step) {
        const Eigen::Vector2f v = field.at({r, c});
        if (!v.allFinite() || v.norm() < 0.05f) continue;
        // Body (x forward, y left) -> image (col right, row down): d_col = -y, d_row = -x.
        const float len = 0.8f * static_cast<float>(arrow_step * s) * std::min(v.norm(), 1.f);
        const cv::Point from(c * s + s / 2, r * s + s / 2);
        const cv::Point tip(static_cast<int>(std::lround(from.x - v.y() * len)),
                            static_cast<int>(std::lround(from.y - v.x() * len)));
        cv::arrowedLine(rgb, from, tip, cv::Scalar(0, 0, 0), 1, cv::LINE_AA, 0, 0.3);
      }
    }
  }
  return img;
}

void drawPath(RgbImage* image, const core::GridGeometry& g, const core::Path& path, Rgb colour,
              int thickness) {
  if (image == nullptr || path.size() < 2) return;
  cv::Mat m = wrap(image);
  std::vector<cv::Point> pts;
  for (const Eigen::Vector2d& p : path.points) {
    const Eigen::Vector2d rc = g.toCellCoords(p);
    if (!rc.allFinite() || std::abs(rc.x()) > 1e6 || std::abs(rc.y()) > 1e6) continue;
    pts.emplace_back(static_cast<int>(std::lround(rc.y())), static_cast<int>(std::lround(rc.x())));
  }
  cv::polylines(m, pts, false, cv::Scalar(colour[0], colour[1], colour[2]), thickness, cv::LINE_AA);
}

core::Status writePng(const std::filesystem::path& file, const RgbImage& image) {
  if (image.rows <= 0 || image.cols <= 0 ||
      image.rgb.size() != static_cast<std::size_t>(image.rows) * image.cols * 3) {
    return core::invalidArgument("writePng " + file.string() + ": the image is empty or malformed");
  }
  cv::Mat rgb(image.rows, image.cols, CV_8UC3, const_cast<std::uint8_t*>(image.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  std::vector<std::uint8_t> png;
  if (!cv::imencode(".png", bgr, png))
    return core::ioError("writePng " + file.string() + ": encoding failed");
  return io::writeFileAtomic(
      file, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
}

}  // namespace orfield::observe
