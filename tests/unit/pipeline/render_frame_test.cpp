// `orfield render`'s pictures are panels a person can read: each PNG written has the panel
// layout (title band above the body, key strip beside it) of its frame panel, holds that body
// unchanged, carries dark title text on a white band, and is titled "seq S | frame F | what" with
// the key that fits it (the field hue wheel for fields, the forward arrow otherwise). A field
// that fails is listed with its error and gets no picture; an observation without free space
// gets no mask pictures; a folder that cannot be created is an error naming it.
#include "orfield/pipeline/reports/render_frame.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "orfield/pipeline/tools/synthetic_scene.hpp"
#include "orfield/plugin/field_source.hpp"

namespace orfield::pipeline {
namespace {

namespace fs = std::filesystem;

class ForwardField : public plugin::FieldSource {
 public:
  core::Status configure(const plugin::PluginContext&) override { return core::Status::ok(); }
  core::Status compute(const core::Observation& obs, core::OrField* field) override {
    *field = core::OrField::uniform(obs.geometry, {1.f, 0.f});
    return core::Status::ok();
  }
};

class BrokenField : public plugin::FieldSource {
 public:
  core::Status configure(const plugin::PluginContext&) override { return core::Status::ok(); }
  core::Status compute(const core::Observation&, core::OrField*) override {
    return core::Status(core::StatusCode::kInternal, "no field today");
  }
};

// The PNG as RGB (OpenCV reads BGR).
observe::RgbImage readRgb(const fs::path& file) {
  const cv::Mat m = cv::imread(file.string(), cv::IMREAD_COLOR);
  observe::RgbImage img{m.rows, m.cols, {}};
  for (int y = 0; y < m.rows; ++y) {
    for (int x = 0; x < m.cols; ++x) {
      const cv::Vec3b bgr = m.at<cv::Vec3b>(y, x);
      img.rgb.insert(img.rgb.end(), {bgr[2], bgr[1], bgr[0]});
    }
  }
  return img;
}

observe::Rgb pixel(const observe::RgbImage& img, int x, int y) {
  const std::size_t k = 3 * (static_cast<std::size_t>(y) * img.cols + x);
  return {img.rgb[k], img.rgb[k + 1], img.rgb[k + 2]};
}

// Pixels of `rect` in `img` that differ from the same pixel of `body` (of the rect's size).
int differing(const observe::RgbImage& img, const eval::PixelRect& rect,
              const observe::RgbImage& body) {
  int n = 0;
  for (int y = 0; y < rect.h; ++y) {
    for (int x = 0; x < rect.w; ++x) n += pixel(img, rect.x + x, rect.y + y) != pixel(body, x, y);
  }
  return n;
}

int countIf(const observe::RgbImage& img, const eval::PixelRect& r, bool (*test)(observe::Rgb)) {
  int n = 0;
  for (int y = r.y; y < r.y + r.h; ++y) {
    for (int x = r.x; x < r.x + r.w; ++x) n += test(pixel(img, x, y));
  }
  return n;
}

bool dark(observe::Rgb c) { return c[0] < 80 && c[1] < 80 && c[2] < 80; }
bool white(observe::Rgb c) { return c[0] == 255 && c[1] == 255 && c[2] == 255; }
bool red(observe::Rgb c) { return c[0] > 200 && c[1] < 60 && c[2] < 60; }

bool hasLegend(const eval::PanelText& text, const std::string& entry) {
  return std::any_of(text.legend.begin(), text.legend.end(),
                     [&](const eval::LegendEntry& e) { return e.text == entry; });
}

class RenderFrameTest : public ::testing::Test {
 protected:
  void SetUp() override {
    out_ = fs::temp_directory_path() / ("orfield_render_frame_" + std::to_string(::getpid()));
    fields_.sources = {{"Fw", std::make_shared<ForwardField>()},
                       {"Broken", std::make_shared<BrokenField>()}};
  }
  void TearDown() override { fs::remove_all(out_); }

  // The written picture is `panel` composed: the layout's size, the body unchanged, a white
  // title band with dark text in it.
  void expectPanel(const fs::path& file, const FramePanel& panel) {
    SCOPED_TRACE(file.string());
    ASSERT_TRUE(fs::exists(file));
    const observe::RgbImage img = readRgb(file);
    const observe::RgbImage& body = panel.canvas.image;
    const eval::PanelLayout l = eval::panelLayout(body.cols, body.rows, panel.text);
    ASSERT_EQ(img.cols, l.cols);
    ASSERT_EQ(img.rows, l.rows);
    EXPECT_GT(img.cols, body.cols);  // the key strip
    EXPECT_GT(img.rows, body.rows);  // the title band
    EXPECT_EQ(differing(img, l.body, body), 0);
    EXPECT_GT(countIf(img, l.title, dark), 100);  // the title's text
    EXPECT_GT(countIf(img, l.title, white), l.title.w * l.title.h / 2);
    EXPECT_GT(countIf(img, l.legend, dark), 100);  // the legend's frame and text
    EXPECT_GT(countIf(img, l.scale_bar, dark), 50);
  }

  core::Observation obs_ = straightRoadObservation(core::GridGeometry::centred(0.16, 120, 120));
  observe::FieldSet fields_;
  fs::path out_;
  const FrameLabel label_{"00", 7, {}};
};

TEST_F(RenderFrameTest, EveryPictureIsAPanelWithTitleLegendKeyAndScaleBar) {
  auto result = renderFrame(obs_, fields_, out_, label_);
  ASSERT_TRUE(result.hasValue()) << result.status().message();
  const std::vector<fs::path> expected = {out_ / "bev.png", out_ / "free_space.png",
                                          out_ / "full_free_space.png", out_ / "field_Fw.png"};
  EXPECT_EQ(result->pictures, expected);
  const core::Path truth = obs_.frame->ground_truth->future_ego;

  const FramePanel bev = bevPanel(label_, obs_, truth);
  EXPECT_EQ(bev.text.title, "seq 00 | frame 7 | BEV features");
  EXPECT_EQ(bev.text.key, eval::DirectionKey::kForward);
  for (const char* entry : {"red: mean intensity", "green: max height", "blue: point density",
                            "OSM route window", "ground truth", "ego, forward"})
    EXPECT_TRUE(hasLegend(bev.text, entry)) << entry;
  expectPanel(out_ / "bev.png", bev);

  const FramePanel free = freeSpacePanel(label_, "free space", *obs_.free_space, obs_);
  EXPECT_EQ(free.text.title, "seq 00 | frame 7 | free space");
  EXPECT_EQ(free.text.key, eval::DirectionKey::kForward);
  EXPECT_TRUE(hasLegend(free.text, "free (drivable)"));
  expectPanel(out_ / "free_space.png", free);
  expectPanel(out_ / "full_free_space.png",
              freeSpacePanel(label_, "full free space (past and future scans)",
                             *obs_.full_free_space, obs_));

  const FramePanel field =
      fieldPanel(label_, "Fw", core::OrField::uniform(obs_.geometry, {1.f, 0.f}), obs_, truth);
  EXPECT_EQ(field.text.title, "seq 00 | frame 7 | field Fw");
  EXPECT_EQ(field.text.key, eval::DirectionKey::kFieldDirection);
  for (const char* entry : {"route curve", "OSM route window", "ground truth", "field arrows"})
    EXPECT_TRUE(hasLegend(field.text, entry)) << entry;
  expectPanel(out_ / "field_Fw.png", field);
  // Forward at full strength is red in the one hue map: most of the body, under the overlays.
  const observe::RgbImage img = readRgb(out_ / "field_Fw.png");
  const eval::PanelLayout l =
      eval::panelLayout(field.canvas.image.cols, field.canvas.image.rows, field.text);
  EXPECT_GT(countIf(img, l.body, red), l.body.w * l.body.h / 2);
}

TEST_F(RenderFrameTest, AFailedFieldIsListedWithItsErrorAndGetsNoPicture) {
  auto result = renderFrame(obs_, fields_, out_, label_);
  ASSERT_TRUE(result.hasValue()) << result.status().message();
  ASSERT_EQ(result->fields.size(), 2u);
  EXPECT_EQ(result->fields[0].id, "Fw");
  EXPECT_TRUE(result->fields[0].status.isOk());
  EXPECT_EQ(result->fields[0].png, out_ / "field_Fw.png");
  EXPECT_NEAR(result->fields[0].mean_strength, 1.0, 1e-6);
  EXPECT_EQ(result->fields[1].id, "Broken");
  EXPECT_EQ(result->fields[1].status.message(), "no field today");
  EXPECT_TRUE(result->fields[1].png.empty());
  EXPECT_FALSE(fs::exists(out_ / "field_Broken.png"));
}

TEST_F(RenderFrameTest, WithoutFreeSpaceNoMaskPictureIsWritten) {
  obs_.free_space.reset();
  obs_.full_free_space.reset();
  auto result = renderFrame(obs_, fields_, out_, label_);
  ASSERT_TRUE(result.hasValue()) << result.status().message();
  const std::vector<fs::path> expected = {out_ / "bev.png", out_ / "field_Fw.png"};
  EXPECT_EQ(result->pictures, expected);
  EXPECT_FALSE(fs::exists(out_ / "free_space.png"));
}

TEST_F(RenderFrameTest, AFolderThatCannotBeCreatedIsAnErrorNamingIt) {
  fs::create_directories(out_);
  std::ofstream(out_ / "file") << "not a folder";
  auto result = renderFrame(obs_, fields_, out_ / "file" / "pictures", label_);
  ASSERT_FALSE(result.hasValue());
  EXPECT_NE(result.status().message().find((out_ / "file" / "pictures").string()),
            std::string::npos)
      << result.status().message();
}

}  // namespace
}  // namespace orfield::pipeline
