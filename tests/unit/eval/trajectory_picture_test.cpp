// The trajectory picture: a PNG whose map part has the expected width with each layer's colour
// in it, framed on the driven part (not the whole OSM route), with a title band and a key strip;
// and the refusals (empty ground truth, bad options) that name the file and write nothing.
#include "orfield/eval/trajectory_picture.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <filesystem>
#include <limits>

namespace orfield::eval {
namespace {

std::filesystem::path tempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("orfield_trajectory_picture_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

core::Path arc(double radius, double lateral, int n) {
  core::Path p;
  for (int i = 0; i <= n; ++i) {
    const double a = 0.5 * M_PI * i / n;
    p.points.emplace_back((radius + lateral) * std::sin(a),
                          radius - (radius + lateral) * std::cos(a));
  }
  return p;
}

// Pixels whose colour (BGR image) is within `tol` of rgb on every channel.
int countColour(const cv::Mat& bgr, int r, int g, int b, int tol = 8) {
  int n = 0;
  for (int row = 0; row < bgr.rows; ++row) {
    for (int col = 0; col < bgr.cols; ++col) {
      const cv::Vec3b px = bgr.at<cv::Vec3b>(row, col);
      if (std::abs(px[2] - r) <= tol && std::abs(px[1] - g) <= tol && std::abs(px[0] - b) <= tol)
        ++n;
    }
  }
  return n;
}

TEST(TrajectoryPicture, WritesAPngWithTheMethodColours) {
  const auto dir = tempDir("ok");
  const auto file = dir / "scene.png";
  core::Path fused_a = arc(50.0, 1.5, 60);
  fused_a.points[10].x() = std::numeric_limits<double>::quiet_NaN();  // skipped, no crash
  const std::vector<TrajectoryLayer> methods = {
      {"Field-Bezier", fused_a, {31, 119, 180}},
      {"Field-RRT*", arc(50.0, -1.5, 60), {255, 127, 14}}};
  TrajectoryPictureOptions options;
  options.width_px = 800;
  const core::Status s =
      writeTrajectoryPicture(file, arc(50.0, 0.0, 100), arc(50.0, 3.0, 20), methods, options);
  ASSERT_TRUE(s.isOk()) << s.toString();
  const cv::Mat img = cv::imread(file.string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty());
  const MapView view = trajectoryFrame(arc(50.0, 0.0, 100), {}, options);
  EXPECT_EQ(view.cols, 800);
  EXPECT_GT(img.cols, 800);  // the key strip
  EXPECT_GE(view.rows, 200);
  EXPECT_LE(view.rows, 4 * 800);
  // Equal scaling: the extent is about 50 m x 50 m plus the margins, so the map is square-ish.
  EXPECT_NEAR(view.rows, view.cols, 40);
  EXPECT_GE(img.rows, view.rows);
  EXPECT_GT(countColour(img, 31, 119, 180), 100);  // first method: blue
  EXPECT_GT(countColour(img, 255, 127, 14), 100);  // second method: orange
  EXPECT_GT(countColour(img, 0, 0, 0), 100);       // ground truth and text: black
  std::filesystem::remove_all(dir);
}

TEST(TrajectoryPicture, EmptyGroundTruthIsAnErrorNamingTheFileAndWritesNothing) {
  const auto dir = tempDir("empty");
  const auto file = dir / "empty.png";
  const core::Status s =
      writeTrajectoryPicture(file, {}, arc(50.0, 0.0, 10), {{"m", arc(50.0, 0.0, 10)}});
  EXPECT_EQ(s.code(), core::StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find(file.string()), std::string::npos) << s.message();
  EXPECT_FALSE(std::filesystem::exists(file));
  EXPECT_TRUE(std::filesystem::is_empty(dir));

  core::Path all_nan;
  all_nan.points.assign(3, Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN()));
  EXPECT_FALSE(writeTrajectoryPicture(file, all_nan, {}, {}).isOk());
  EXPECT_FALSE(std::filesystem::exists(file));
  std::filesystem::remove_all(dir);
}

TEST(TrajectoryPicture, BadOptionsAreNamed) {
  const auto dir = tempDir("options");
  const auto file = dir / "bad.png";
  TrajectoryPictureOptions options;
  options.width_px = 10;
  core::Status s = writeTrajectoryPicture(file, arc(10.0, 0.0, 10), {}, {}, options);
  EXPECT_NE(s.message().find("width_px = 10"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find(file.string()), std::string::npos) << s.message();
  options = {};
  options.margin_m = -1.0;
  s = options.validate();
  EXPECT_NE(s.message().find("margin_m"), std::string::npos) << s.message();
  EXPECT_FALSE(std::filesystem::exists(file));
  std::filesystem::remove_all(dir);
}

TEST(TrajectoryPicture, ASinglePointAndALongNarrowSceneStayWithinBounds) {
  const auto dir = tempDir("bounds");
  core::Path point;
  point.points = {{5.0, 5.0}};
  ASSERT_TRUE(writeTrajectoryPicture(dir / "point.png", point, {}, {}).isOk());
  cv::Mat img = cv::imread((dir / "point.png").string(), cv::IMREAD_COLOR);
  EXPECT_EQ(trajectoryFrame(point).cols, 1200);
  EXPECT_GT(img.cols, 1200);
  core::Path tall;
  tall.points = {{0.0, 0.0}, {0.0, 5000.0}};
  TrajectoryPictureOptions options;
  options.width_px = 300;
  ASSERT_TRUE(writeTrajectoryPicture(dir / "tall.png", tall, {}, {}, options).isOk());
  img = cv::imread((dir / "tall.png").string(), cv::IMREAD_COLOR);
  EXPECT_EQ(trajectoryFrame(tall, {}, options).cols, 300);
  EXPECT_EQ(trajectoryFrame(tall, {}, options).rows, 1200);
  EXPECT_EQ(img.rows, 1200 + 40);  // the map and the title band
  std::filesystem::remove_all(dir);
}

// The demo's defect: a 100 m drive on a 1 km OSM route gave a 1200 x 3793 picture with the data
// in a strip. The frame follows the driven part; the route is clipped to it.
TEST(TrajectoryPicture, TheFrameFollowsTheDrivenPartNotTheWholeRoute) {
  const auto dir = tempDir("frame");
  core::Path driven, route;
  for (int i = 0; i <= 100; ++i) driven.points.emplace_back(i, 0.0);  // 100 m east
  route.points = {{-20.0, 0.0}, {100.0, 0.0}, {100.0, 1000.0}, {-500.0, 1000.0}};
  TrajectoryPictureOptions options;
  options.width_px = 1200;
  options.margin_m = 10.0;
  core::Path stray = driven;  // a method that flies off 500 m does not widen the frame
  stray.points.emplace_back(100.0, 500.0);
  const MapView view = trajectoryFrame(driven, {{"stray", stray}}, options);
  // 120 m wide, 21 m tall (at least 1 m of extent plus the margins): 210 px, not the route's 1 km.
  EXPECT_EQ(view.cols, 1200);
  EXPECT_EQ(view.rows, 210);
  EXPECT_NEAR(view.scale, 10.0, 1e-9);  // px per metre: 1200 px / 120 m
  const Eigen::Vector2d start = view.toPixel(driven.points.front());
  const Eigen::Vector2d end = view.toPixel(driven.points.back());
  EXPECT_NEAR(start.x(), 100.0, 1e-6);  // the margin, 10 m
  EXPECT_NEAR(end.x(), 1100.0, 1e-6);
  EXPECT_NEAR(start.y(), 105.0, 1e-6);  // centred vertically
  const auto file = dir / "frame.png";
  ASSERT_TRUE(
      writeTrajectoryPicture(file, driven, route, {{"m", driven, {0, 130, 200}}}, options).isOk());
  const cv::Mat img = cv::imread(file.string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty());
  EXPECT_LT(img.rows, 500);  // title band + 210 px map (or the key strip's height)
  // The driven line is black along 90 % of the map's width (row 40 + 105: the title band above).
  int black = 0;
  for (int col = 100; col <= 1100; ++col) {
    const cv::Vec3b px = img.at<cv::Vec3b>(40 + 105, col);
    black += px[0] < 60 && px[1] < 60 && px[2] < 60;
  }
  // The method's blue is drawn over the ground truth; count either.
  EXPECT_GT(black + countColour(img.rowRange(145, 146), 0, 130, 200), 900);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace orfield::eval
