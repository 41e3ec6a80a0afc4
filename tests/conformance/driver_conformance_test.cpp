// Driver conformance: every driver plugin of the build streams valid frames (finite poses with a
// proper rotation, clouds that validate, increasing indices, non-decreasing stamps, a finite
// route, a ground-truth future that starts at the ego), ends with kEndOfData and keeps saying so,
// reports a frame count consistent with what it streamed, is deterministic, answers bad calls
// with a Status, and, where it seeks, delivers after seek(i) the i-th frame of a sequential read.
// Drivers with a required `root:` get a small SemanticKITTI-layout sequence written by the
// simulator's recorder; frame-count keys (`frames`, `max_frames`) are set to 4.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>

#include "conformance_util.hpp"
#include "orfield/plugin/driver.hpp"
#include "orfield/plugin/frame_access.hpp"
#include "orfield/sim/recorder.hpp"

namespace orfield::conformance {
namespace {

namespace fs = std::filesystem;

constexpr int kFrames = 4;

// A recorded 6-frame sequence "00" shared by the driver tests of this process, removed at exit.
struct Dataset {
  fs::path root;
  Dataset() {
    root =
        fs::path(::testing::TempDir()) / ("orfield_driver_conformance_" + std::to_string(getpid()));
    fs::remove_all(root);
    sim::SimConfig cfg;
    cfg.town.size_m = 160.0;
    cfg.town.block_m = 60.0;
    cfg.frames = 6;
    cfg.seed = 2;
    auto rec = sim::recordSequence(cfg, root);
    EXPECT_TRUE(rec.hasValue()) << rec.status().toString();
  }
  ~Dataset() {
    std::error_code ec;
    fs::remove_all(root, ec);
  }
};

const fs::path& datasetRoot() {
  static const Dataset dataset;
  return dataset.root;
}

// Drivers with a `bag:` parameter (ros1) get that sequence as a rosbag, written by the
// orfield-bag converter of the build (<build>/bin; the test itself links no ROS).
fs::path datasetBag() {
  static const fs::path bag = [] {
    const fs::path out = datasetRoot() / "00.bag";
    const fs::path tool =
        fs::path(ORFIELD_PLUGIN_BUILD_DIR).parent_path().parent_path().parent_path() / "bin" /
        "orfield-bag";  // <build>/lib/orfield/plugins -> <build>/bin
    const std::string cmd = "'" + tool.string() + "' write '" +
                            (datasetRoot() / "sequences" / "00").string() + "' '" + out.string() +
                            "' > /dev/null";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    return out;
  }();
  return bag;
}

class DriverConformance : public ::testing::TestWithParam<std::string> {
 protected:
  plugin::PluginContext context() {
    plugin::PluginContext ctx = defaultContext(GetParam());
    const plugin::PluginInfo& i = info(GetParam());
    for (const config::ParamSpec& p : i.schema->params) {
      if (p.name == "frames" || p.name == "max_frames") ctx.params[p.name] = kFrames;
      if (p.name == "root") ctx.params["root"] = datasetRoot().string();
      if (p.name == "bag") ctx.params["bag"] = datasetBag().string();
    }
    return ctx;
  }

  bool runnable(std::string* why) {
    const plugin::PluginInfo& i = info(GetParam());
    if (!i.schema) return true;
    for (const config::ParamSpec& p : i.schema->params) {
      if (p.required && p.name != "root") {
        *why = GetParam() + " needs the required parameter '" + p.name + "'";
        return false;
      }
    }
    return true;
  }

  std::shared_ptr<plugin::Driver> create() {
    auto d = host().createDriver(GetParam(), context());
    EXPECT_TRUE(d.hasValue()) << d.status().toString();
    return d ? d.value() : nullptr;
  }

  // Streams until kEndOfData (at most 50 frames).
  std::vector<core::Frame> stream(plugin::Driver& driver, core::Status* last) {
    std::vector<core::Frame> frames;
    for (int i = 0; i < 50; ++i) {
      core::Frame f;
      *last = driver.next(&f);
      if (!last->isOk()) break;
      frames.push_back(std::move(f));
    }
    return frames;
  }
};

bool finite(const core::Pose3& p) { return p.matrix().allFinite(); }

TEST_P(DriverConformance, StreamsValidFramesThenEndOfData) {
  std::string why;
  if (!runnable(&why)) GTEST_SKIP() << why;
  auto driver = create();
  ASSERT_TRUE(driver);
  core::Status last;
  const std::vector<core::Frame> frames = stream(*driver, &last);
  EXPECT_EQ(last.code(), core::StatusCode::kEndOfData) << last.toString();
  ASSERT_GE(frames.size(), 2u) << "a driver must stream at least two frames of this dataset";
  EXPECT_LE(frames.size(), static_cast<std::size_t>(kFrames));
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const core::Frame& f = frames[k];
    SCOPED_TRACE("frame " + std::to_string(f.index));
    ASSERT_TRUE(finite(f.pose));
    const Eigen::Matrix3d r = f.pose.rotation();
    EXPECT_TRUE((r.transpose() * r).isIdentity(1e-6)) << "pose rotation is not orthonormal";
    EXPECT_NEAR(r.determinant(), 1.0, 1e-6);
    EXPECT_TRUE(f.cloud.validate().isOk()) << f.cloud.validate().toString();
    if (k > 0) {
      EXPECT_GT(f.index, frames[k - 1].index);
      EXPECT_GE(f.stamp_s, frames[k - 1].stamp_s);
    }
    if (f.route) {
      for (const Eigen::Vector2d& p : f.route->points) ASSERT_TRUE(p.allFinite());
    }
    if (f.ground_truth && !f.ground_truth->future_ego.empty()) {
      EXPECT_LT(f.ground_truth->future_ego.points.front().norm(), 0.5)
          << "the ground-truth future starts at the ego";
      for (const Eigen::Vector2d& p : f.ground_truth->future_ego.points) ASSERT_TRUE(p.allFinite());
    }
  }
  // After the end, the end again (no crash, no new frames).
  core::Frame extra;
  EXPECT_EQ(driver->next(&extra).code(), core::StatusCode::kEndOfData);
}

TEST_P(DriverConformance, FrameCountIsUnknownOrWhatItStreams) {
  std::string why;
  if (!runnable(&why)) GTEST_SKIP() << why;
  auto driver = create();
  ASSERT_TRUE(driver);
  const std::int64_t count = driver->frameCount();
  core::Status last;
  const auto frames = stream(*driver, &last);
  if (count >= 0) {
    EXPECT_EQ(count, static_cast<std::int64_t>(frames.size()));
  }
}

TEST_P(DriverConformance, SameParametersStreamTheSameFrames) {
  std::string why;
  if (!runnable(&why)) GTEST_SKIP() << why;
  auto a = create(), b = create();
  ASSERT_TRUE(a && b);
  core::Status la, lb;
  const auto fa = stream(*a, &la), fb = stream(*b, &lb);
  ASSERT_EQ(fa.size(), fb.size());
  for (std::size_t k = 0; k < fa.size(); ++k) {
    EXPECT_EQ(fa[k].index, fb[k].index);
    EXPECT_TRUE(fa[k].pose.isApprox(fb[k].pose, 1e-12));
    EXPECT_EQ(fa[k].cloud.size(), fb[k].cloud.size());
  }
}

TEST_P(DriverConformance, BadCallsAnswerWithAStatus) {
  std::string why;
  if (!runnable(&why)) GTEST_SKIP() << why;
  auto driver = create();
  ASSERT_TRUE(driver);
  EXPECT_FALSE(driver->next(nullptr).isOk());
  core::Trajectory empty;
  const core::Status st = driver->command(empty);  // open loop: unimplemented; closed: ok/error
  EXPECT_TRUE(st.isOk() || st.code() == core::StatusCode::kUnimplemented ||
              st.code() == core::StatusCode::kInvalidArgument ||
              st.code() == core::StatusCode::kFailedPrecondition)
      << st.toString();
}

bool sameFrame(const core::Frame& a, const core::Frame& b) {
  if (a.sequence != b.sequence || a.index != b.index || a.stamp_s != b.stamp_s) return false;
  if (!a.pose.isApprox(b.pose, 1e-12) || a.cloud.points.size() != b.cloud.points.size())
    return false;
  for (std::size_t i = 0; i < a.cloud.points.size(); ++i) {
    const core::PointXYZI &p = a.cloud.points[i], &q = b.cloud.points[i];
    if (p.x != q.x || p.y != q.y || p.z != q.z || p.intensity != q.intensity) return false;
  }
  if (a.cloud.labels != b.cloud.labels || a.ground_truth.has_value() != b.ground_truth.has_value())
    return false;
  if (!a.ground_truth) return true;
  return a.ground_truth->future_ego.points == b.ground_truth->future_ego.points &&
         a.ground_truth->full_observation.points.size() ==
             b.ground_truth->full_observation.points.size();
}

// Drivers that seek (plugin/frame_access.hpp): seek(i) then next() is the i-th frame of a
// sequential read, backwards and forwards; a pose-only read carries the same sequence, index,
// stamp and pose; seek to the end gives kEndOfData and a negative position is an error.
TEST_P(DriverConformance, SeekThenNextIsTheSequentialFrame) {
  std::string why;
  if (!runnable(&why)) GTEST_SKIP() << why;
  auto driver = create(), reference = create();
  ASSERT_TRUE(driver && reference);
  if (driver->seek(0).code() == core::StatusCode::kUnimplemented)
    GTEST_SKIP() << GetParam() << " does not seek";
  core::Status last;
  const std::vector<core::Frame> frames = stream(*reference, &last);
  ASSERT_GE(frames.size(), 3u);
  for (std::size_t i : {frames.size() - 1, std::size_t{1}, std::size_t{0}, frames.size() - 2}) {
    SCOPED_TRACE("seek(" + std::to_string(i) + ")");
    ASSERT_TRUE(driver->seek(static_cast<std::int64_t>(i)).isOk());
    core::Frame f;
    ASSERT_TRUE(driver->next(&f).isOk());
    EXPECT_TRUE(sameFrame(f, frames[i])) << "frame " << f.index << " vs " << frames[i].index;
    core::Frame pose_only;
    plugin::requestPoseOnly(&pose_only);
    ASSERT_TRUE(driver->seek(static_cast<std::int64_t>(i)).isOk());
    ASSERT_TRUE(driver->next(&pose_only).isOk());
    EXPECT_EQ(pose_only.index, frames[i].index);
    EXPECT_EQ(pose_only.stamp_s, frames[i].stamp_s);
    EXPECT_TRUE(pose_only.pose.isApprox(frames[i].pose, 1e-12));
  }
  ASSERT_TRUE(driver->seek(static_cast<std::int64_t>(frames.size())).isOk());
  core::Frame end;
  EXPECT_EQ(driver->next(&end).code(), core::StatusCode::kEndOfData);
  EXPECT_EQ(driver->seek(-1).code(), core::StatusCode::kInvalidArgument);
}

std::vector<std::string> drivers() { return builtPluginTypes(plugin::PluginKind::kDriver); }

INSTANTIATE_TEST_SUITE_P(AllDrivers, DriverConformance, ::testing::ValuesIn(drivers()), testName);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(DriverConformance);

}  // namespace
}  // namespace orfield::conformance
