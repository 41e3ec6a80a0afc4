#include "orfield/log/logging.hpp"

#include <gtest/gtest.h>
#include <ompl/util/Console.h>
#include <spdlog/sinks/ringbuffer_sink.h>

namespace orfield::log {
namespace {

TEST(Logging, ParseLevelAcceptsSpdlogNamesAndListsThemOnError) {
  EXPECT_EQ(parseLevel("debug").value(), spdlog::level::debug);
  auto bad = parseLevel("loud");
  ASSERT_FALSE(bad.hasValue());
  EXPECT_NE(bad.status().message().find("'loud'"), std::string::npos);
  EXPECT_NE(bad.status().message().find("trace, debug"), std::string::npos);
}

TEST(Logging, ChildLoggerSharesSinksAndLevel) {
  auto ring = std::make_shared<spdlog::sinks::ringbuffer_sink_mt>(8);
  auto parent = std::make_shared<spdlog::logger>("run", ring);
  parent->set_level(spdlog::level::warn);
  auto child = childLogger(parent, "RRT");
  child->info("hidden");
  child->warn("shown");
  const auto lines = ring->last_formatted();
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_NE(lines[0].find("[RRT]"), std::string::npos);
  EXPECT_NE(lines[0].find("shown"), std::string::npos);
}

TEST(Logging, OmplConsoleOutputIsRoutedIntoTheLogger) {
  auto ring = std::make_shared<spdlog::sinks::ringbuffer_sink_mt>(8);
  auto logger = std::make_shared<spdlog::logger>("ompl-test", ring);
  logger->set_level(spdlog::level::info);
  routeOmplOutput(logger);
  OMPL_WARN("sampler ran out of states %d", 3);
  const auto lines = ring->last_formatted();
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_NE(lines[0].find("[ompl] sampler ran out of states 3"), std::string::npos) << lines[0];
  EXPECT_NE(lines[0].find("warning"), std::string::npos) << lines[0];
}

}  // namespace
}  // namespace orfield::log
