// Behaviour of the template driver, loaded through the plugin host like any other plugin.
#include <gtest/gtest.h>

#include "orfield/log/logging.hpp"
#include "orfield/plugin/plugin_host.hpp"

namespace {

std::shared_ptr<orfield::plugin::Driver> loadDriver(orfield::plugin::PluginHost& host,
                                                    YAML::Node params = {}) {
  host.setSearchPaths({TEMPLATE_DRIVER_PLUGIN_DIR});
  EXPECT_TRUE(host.scan().isOk());
  auto info = host.find("template_driver");
  EXPECT_TRUE(info.hasValue()) << info.status().message();
  if (!info) return nullptr;
  orfield::plugin::PluginContext ctx;
  ctx.params = info.value()->schema->defaults();
  for (const auto& kv : params) ctx.params[kv.first.as<std::string>()] = kv.second;
  auto driver = host.createDriver("template_driver", ctx);
  EXPECT_TRUE(driver.hasValue()) << driver.status().message();
  return driver ? driver.value() : nullptr;
}

TEST(TemplateDriver, StreamsAStraightDriveThenEndOfData) {
  orfield::plugin::PluginHost host(orfield::log::makeLogger("test", spdlog::level::warn));
  YAML::Node params;
  params["frames"] = 3;
  params["speed_mps"] = 10.0;
  auto driver = loadDriver(host, params);
  ASSERT_TRUE(driver);
  EXPECT_EQ(driver->frameCount(), 3);
  for (int i = 0; i < 3; ++i) {
    orfield::core::Frame frame;
    ASSERT_TRUE(driver->next(&frame).isOk());
    EXPECT_EQ(frame.index, i);
    EXPECT_NEAR(frame.stamp_s, 0.1 * i, 1e-12);
    EXPECT_NEAR(frame.pose.translation().x(), 1.0 * i, 1e-12);
    ASSERT_TRUE(frame.route);
    EXPECT_GT(frame.route->points.size(), 2u);
    ASSERT_TRUE(frame.ground_truth);
    EXPECT_NEAR(frame.ground_truth->future_ego.points.front().norm(), 0.0, 1e-12);
  }
  orfield::core::Frame end;
  EXPECT_EQ(driver->next(&end).code(), orfield::core::StatusCode::kEndOfData);
}

TEST(TemplateDriver, SeekGivesTheFrameASequentialReadGives) {
  orfield::plugin::PluginHost host(orfield::log::makeLogger("test", spdlog::level::warn));
  YAML::Node params;
  params["frames"] = 5;
  auto driver = loadDriver(host, params);
  ASSERT_TRUE(driver);
  std::vector<orfield::core::Frame> sequential(5);
  for (auto& f : sequential) ASSERT_TRUE(driver->next(&f).isOk());
  ASSERT_TRUE(driver->seek(3).isOk());
  orfield::core::Frame third;
  ASSERT_TRUE(driver->next(&third).isOk());
  EXPECT_EQ(third.index, sequential[3].index);
  EXPECT_TRUE(third.pose.isApprox(sequential[3].pose));
  EXPECT_EQ(third.stamp_s, sequential[3].stamp_s);
  ASSERT_TRUE(driver->seek(5).isOk());
  EXPECT_EQ(driver->next(&third).code(), orfield::core::StatusCode::kEndOfData);
  EXPECT_EQ(driver->seek(-1).code(), orfield::core::StatusCode::kInvalidArgument);
  EXPECT_TRUE(driver->publish(orfield::plugin::CycleReport{}).isOk());
}

TEST(TemplateDriver, RefusesANullFrame) {
  orfield::plugin::PluginHost host(orfield::log::makeLogger("test", spdlog::level::warn));
  auto driver = loadDriver(host);
  ASSERT_TRUE(driver);
  EXPECT_EQ(driver->next(nullptr).code(), orfield::core::StatusCode::kInvalidArgument);
}

}  // namespace
