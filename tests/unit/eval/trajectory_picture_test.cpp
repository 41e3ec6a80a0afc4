// The trajectory picture: a PNG of the expected width with the method colour in it, and the
// refusals (empty ground truth, bad options) that name the file and write nothing.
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
  const std::vector<TrajectoryLayer> methods = {{"Field-Bezier", fused_a},
                                                {"Field-RRT*", arc(50.0, -1.5, 60)}};
  TrajectoryPictureOptions options;
  options.width_px = 800;
  const core::Status s =
      writeTrajectoryPicture(file, arc(50.0, 0.0, 100), arc(50.0, 3.0, 20), methods, options);
  ASSERT_TRUE(s.isOk()) << s.toString();
  const cv::Mat img = cv::imread(file.string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, 800);
  EXPECT_GE(img.rows, 200);
  EXPECT_LE(img.rows, 4 * 800);
  // Equal scaling: the extent is about 50 m x 50 m plus the margins, so the picture is square-ish.
  EXPECT_NEAR(img.rows, img.cols, 40);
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
  EXPECT_EQ(img.cols, 1200);
  core::Path tall;
  tall.points = {{0.0, 0.0}, {0.0, 5000.0}};
  TrajectoryPictureOptions options;
  options.width_px = 300;
  ASSERT_TRUE(writeTrajectoryPicture(dir / "tall.png", tall, {}, {}, options).isOk());
  img = cv::imread((dir / "tall.png").string(), cv::IMREAD_COLOR);
  EXPECT_EQ(img.cols, 300);
  EXPECT_EQ(img.rows, 1200);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace orfield::eval
