#include "loss_curve.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdio>

#include "orfield/io/atomic_file.hpp"

namespace orfield::learn {

namespace {

struct Axes {
  cv::Rect plot{70, 40, 620, 320};
  double x_max = 1.0, y_max = 1.0;
  cv::Point at(double x, double y) const {
    return {plot.x + static_cast<int>(plot.width * x / x_max),
            plot.y + plot.height - static_cast<int>(plot.height * std::min(y, y_max) / y_max)};
  }
};

void drawFrame(cv::Mat& img, const Axes& a, const std::string& title) {
  const cv::Scalar grey(200, 200, 200), black(0, 0, 0);
  for (int i = 0; i <= 4; ++i) {
    const double y = a.y_max * i / 4.0;
    cv::line(img, a.at(0, y), a.at(a.x_max, y), grey, 1);
    char label[32];
    std::snprintf(label, sizeof(label), "%.2f", y);
    cv::putText(img, label, a.at(0, y) + cv::Point(-55, 4), cv::FONT_HERSHEY_SIMPLEX, 0.4, black);
    std::snprintf(label, sizeof(label), "%.0f deg", y * 180.0);
    cv::putText(img, label, a.at(a.x_max, y) + cv::Point(5, 4), cv::FONT_HERSHEY_SIMPLEX, 0.35,
                black);
  }
  for (int i = 0; i <= 4; ++i) {
    const double x = a.x_max * i / 4.0;
    char label[32];
    std::snprintf(label, sizeof(label), "%.0f", x);
    cv::putText(img, label, a.at(x, 0) + cv::Point(-12, 18), cv::FONT_HERSHEY_SIMPLEX, 0.4, black);
  }
  cv::rectangle(img, a.plot, black, 1);
  cv::putText(img, title + ": wrapped L1 loss [half-turns] vs iteration", {70, 25},
              cv::FONT_HERSHEY_SIMPLEX, 0.5, black);
  cv::putText(img, "training", {560, 395}, cv::FONT_HERSHEY_SIMPLEX, 0.45, {200, 80, 0});
  cv::putText(img, "validation", {460, 395}, cv::FONT_HERSHEY_SIMPLEX, 0.45, {0, 0, 220});
}

}  // namespace

core::Status writeLossCurve(const std::vector<nlohmann::json>& records,
                            const std::filesystem::path& png, const std::string& title) {
  cv::Mat img(410, 760, CV_8UC3, cv::Scalar(255, 255, 255));
  Axes a;
  std::vector<cv::Point2d> train, val;
  for (const auto& r : records) {
    const double it = r.value("iteration", 0.0);
    if (r.contains("loss")) train.push_back({it, r["loss"].get<double>()});
    if (r.contains("val_loss")) val.push_back({it, r["val_loss"].get<double>()});
  }
  for (const auto& p : train) a.x_max = std::max(a.x_max, p.x), a.y_max = std::max(a.y_max, p.y);
  a.y_max = 0.5;  // losses start near 0.5 (random offsets); keep one scale across runs
  for (const auto& p : train) a.y_max = std::max(a.y_max, std::min(1.0, p.y));
  drawFrame(img, a, title);
  for (std::size_t i = 1; i < train.size(); ++i) {
    cv::line(img, a.at(train[i - 1].x, train[i - 1].y), a.at(train[i].x, train[i].y), {200, 80, 0},
             1, cv::LINE_AA);
  }
  for (std::size_t i = 0; i < val.size(); ++i) {
    cv::circle(img, a.at(val[i].x, val[i].y), 3, {0, 0, 220}, cv::FILLED, cv::LINE_AA);
    if (i > 0) {
      cv::line(img, a.at(val[i - 1].x, val[i - 1].y), a.at(val[i].x, val[i].y), {0, 0, 220}, 1,
               cv::LINE_AA);
    }
  }
  std::vector<unsigned char> bytes;
  if (!cv::imencode(".png", img, bytes)) return core::ioError("cannot encode " + png.string());
  return io::writeFileAtomic(png, std::string(bytes.begin(), bytes.end()));
}

}  // namespace orfield::learn
