// The sim driver through the plugin host: open loop streams labelled scans along the route;
// closed loop, following the ground-truth future keeps the car on the road while drifting
// right drives it off the road and gets it reset.
#include <gtest/gtest.h>

#include "orfield/log/logging.hpp"
#include "orfield/plugin/plugin_host.hpp"

namespace {

struct Loaded {
  std::unique_ptr<orfield::plugin::PluginHost> host;
  orfield::core::Expected<std::shared_ptr<orfield::plugin::Driver>> driver{
      orfield::core::internalError("not loaded")};
};

Loaded load(const std::string& yaml) {
  Loaded l;
  l.host = std::make_unique<orfield::plugin::PluginHost>(
      orfield::log::makeLogger("test", spdlog::level::err));
  l.host->setSearchPaths({SIM_PLUGIN_DIR});
  EXPECT_TRUE(l.host->scan().isOk());
  auto info = l.host->find("sim");
  EXPECT_TRUE(info.hasValue());
  if (!info) return l;
  YAML::Node merged = info.value()->schema->defaults();
  for (const auto& kv : YAML::Load(yaml)) merged[kv.first.as<std::string>()] = kv.second;
  orfield::plugin::PluginContext ctx;
  ctx.params = merged;
  ctx.logger = orfield::log::makeLogger("sim", spdlog::level::err);
  l.driver = l.host->createDriver("sim", ctx);
  return l;
}

TEST(SimDriver, OpenLoopStreamsLabelledScansWithRouteAndFuture) {
  auto l = load("{frames: 3}");
  ASSERT_TRUE(l.driver) << l.driver.status().message();
  auto& d = *l.driver.value();
  EXPECT_EQ(d.frameCount(), 3);
  orfield::core::Frame f;
  ASSERT_TRUE(d.next(&f).isOk());
  EXPECT_TRUE(f.pose.isApprox(orfield::core::Pose3::Identity(), 1e-9));
  EXPECT_GT(f.cloud.size(), 50000u);
  EXPECT_TRUE(f.cloud.hasLabels());
  ASSERT_TRUE(f.route);
  ASSERT_TRUE(f.ground_truth);
  EXPECT_GT(f.ground_truth->future_ego.lengthM(), 30.0);
  ASSERT_TRUE(d.next(&f).isOk());
  ASSERT_TRUE(d.next(&f).isOk());
  EXPECT_EQ(d.next(&f).code(), orfield::core::StatusCode::kEndOfData);
  EXPECT_EQ(d.command({}).code(), orfield::core::StatusCode::kUnimplemented);
}

// Drives `frames` steps commanding either the ground-truth future or a steady drift to the right;
// returns how often the car was reset (the driver's end-of-data message carries the count).
std::string driveClosedLoop(bool follow_truth, int frames) {
  auto l = load("{closed_loop: true, frames: " + std::to_string(frames) + "}");
  EXPECT_TRUE(l.driver) << l.driver.status().message();
  if (!l.driver) return "";
  auto& d = *l.driver.value();
  orfield::core::Frame f;
  orfield::core::Status st;
  while ((st = d.next(&f)).isOk()) {
    orfield::core::Trajectory t;
    if (follow_truth) {
      for (const auto& p : f.ground_truth->future_ego.points)
        t.poses.push_back({p.x(), p.y(), 0.0});
    } else {
      for (int i = 0; i <= 10; ++i) t.poses.push_back({1.0 * i, -0.15 * i, 0.0});  // drift right
    }
    EXPECT_TRUE(d.command(t).isOk());
  }
  return st.message();
}

TEST(SimDriver, ClosedLoopFollowingTheRouteNeedsNoIntervention) {
  EXPECT_NE(driveClosedLoop(true, 40).find(" 0 interventions"), std::string::npos);
}

TEST(SimDriver, ClosedLoopSteeringOffTheRoadIsResetWithInterventions) {
  const std::string msg = driveClosedLoop(false, 80);
  EXPECT_EQ(msg.find(" 0 interventions"), std::string::npos) << msg;
  EXPECT_NE(msg.find("interventions"), std::string::npos) << msg;
}

}  // namespace
