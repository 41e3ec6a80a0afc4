// Loading experiments: plugin defaults merged under the experiment, every problem reported with
// file:line and key path, ablation pairs resolved.
#include "orfield/config/experiment.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "orfield/log/logging.hpp"

namespace orfield::config {
namespace {

class ExperimentTest : public ::testing::Test {
 protected:
  ExperimentTest() : host_(log::makeLogger("test", spdlog::level::off)) {
    host_.setSearchPaths({ORFIELD_PLUGIN_BUILD_DIR});
  }

  std::string write(const std::string& text) {
    const std::string path = ::testing::TempDir() + "orfield_experiment_" +
                             std::to_string(::getpid()) + "_" + std::to_string(counter_++) +
                             ".yaml";
    std::ofstream(path) << text;
    return path;
  }

  plugin::PluginHost host_;
  int counter_ = 0;
};

TEST_F(ExperimentTest, DefaultsAreMergedUnderTheExperiment) {
  const std::string file =
      write("name: smoke\nseed: 7\nplanners:\n  A: {plugin: template, length_m: 3}\n");
  auto e = loadExperiment(file, host_);
  ASSERT_TRUE(e.hasValue()) << e.status().message();
  EXPECT_EQ(e->name, "smoke");
  EXPECT_EQ(e->seed, 7u);
  ASSERT_EQ(e->planners.size(), 1u);
  EXPECT_DOUBLE_EQ(e->planners[0].params["length_m"].as<double>(), 3.0);
  EXPECT_DOUBLE_EQ(e->planners[0].params["step_m"].as<double>(), 0.5);  // from the schema
  EXPECT_FALSE(e->planners[0].params["plugin"]);
}

TEST_F(ExperimentTest, OneTypeCanAppearTwiceUnderTwoIds) {
  auto e = loadExperiment(
      write("planners:\n  A: {plugin: template}\n  B: {plugin: template, length_m: 9}\n"), host_);
  ASSERT_TRUE(e.hasValue()) << e.status().message();
  ASSERT_NE(e->findPlanner("B"), nullptr);
  EXPECT_DOUBLE_EQ(e->findPlanner("B")->params["length_m"].as<double>(), 9.0);
  EXPECT_DOUBLE_EQ(e->findPlanner("A")->params["length_m"].as<double>(), 20.0);
}

TEST_F(ExperimentTest, MisspelledKeyGivesFileLineAndKeyPath) {
  const std::string file = write("planners:\n  RRT:\n    plugin: template\n    lenght_m: 3\n");
  auto e = loadExperiment(file, host_);
  ASSERT_FALSE(e.hasValue());
  EXPECT_NE(e.status().message().find(file + ":4:5: planners.RRT.lenght_m: unknown key"),
            std::string::npos)
      << e.status().message();
}

TEST_F(ExperimentTest, WrongValueTypeIsReportedWithItsLocation) {
  const std::string file = write("planners:\n  RRT: {plugin: template, step_m: [1, 2]}\n");
  auto e = loadExperiment(file, host_);
  ASSERT_FALSE(e.hasValue());
  EXPECT_NE(e.status().message().find("planners.RRT.step_m: expected double, got a list"),
            std::string::npos)
      << e.status().message();
}

TEST_F(ExperimentTest, UnknownTypeListsKnownTypesAndSearchedPaths) {
  auto e = loadExperiment(write("planners:\n  X: {plugin: tempalte}\n"), host_);
  ASSERT_FALSE(e.hasValue());
  const std::string& m = e.status().message();
  EXPECT_NE(m.find("unknown plugin type 'tempalte'"), std::string::npos) << m;
  EXPECT_NE(m.find("Did you mean 'template'"), std::string::npos) << m;
  EXPECT_NE(m.find("template (planner)"), std::string::npos) << m;
  EXPECT_NE(m.find(ORFIELD_PLUGIN_BUILD_DIR), std::string::npos) << m;
}

TEST_F(ExperimentTest, MalformedYamlIsAParseErrorWithALine) {
  const std::string file = write("planners:\n  X: {plugin: template\n");
  auto e = loadExperiment(file, host_);
  ASSERT_FALSE(e.hasValue());
  EXPECT_EQ(e.status().code(), core::StatusCode::kParseError);
  EXPECT_NE(e.status().message().find(file + ":"), std::string::npos);
}

TEST_F(ExperimentTest, AllProblemsAreReportedTogether) {
  auto e = loadExperiment(write("colour: red\nseed: -1\nplanners:\n  A: {length_m: 2}\n  B: "
                                "{plugin: template, step_m: 99}\n"),
                          host_);
  ASSERT_FALSE(e.hasValue());
  const std::string& m = e.status().message();
  EXPECT_NE(m.find("4 problem(s)"), std::string::npos) << m;
  EXPECT_NE(m.find("colour: unknown top-level key"), std::string::npos) << m;
  EXPECT_NE(m.find("seed: expected a non-negative integer"), std::string::npos) << m;
  EXPECT_NE(m.find("planners.A.plugin: missing 'plugin: <type>'"), std::string::npos) << m;
  EXPECT_NE(m.find("planners.B.step_m: value 99 is out of range"), std::string::npos) << m;
}

TEST_F(ExperimentTest, AblationPairsMustNameDefinedIds) {
  auto e = loadExperiment(
      write("planners:\n  A: {plugin: template}\nablation: [[Ne, A], [Ne, Z]]\n"), host_);
  ASSERT_FALSE(e.hasValue());
  EXPECT_NE(e.status().message().find("ablation[0]: field id 'Ne' is not defined"),
            std::string::npos);
  EXPECT_NE(e.status().message().find("ablation[1]: planner id 'Z' is not defined"),
            std::string::npos);
}

TEST_F(ExperimentTest, PlannerTypeInTheFieldsSectionIsAKindError) {
  auto e = loadExperiment(write("fields:\n  F: {plugin: template}\n"), host_);
  ASSERT_FALSE(e.hasValue());
  EXPECT_NE(e.status().message().find("is a planner, but this section needs a field_source"),
            std::string::npos)
      << e.status().message();
}

TEST_F(ExperimentTest, PluginPathsAreResolvedAgainstTheConfigFolder) {
  const std::string file =
      write("plugin_paths: [extra_plugins]\nplanners:\n  A: {plugin: template}\n");
  auto e = loadExperiment(file, host_);
  ASSERT_TRUE(e.hasValue()) << e.status().message();
  ASSERT_EQ(e->plugin_paths.size(), 1u);
  EXPECT_EQ(e->plugin_paths[0],
            (std::filesystem::path(file).parent_path() / "extra_plugins").lexically_normal());
  EXPECT_EQ(host_.searchPaths().back(), e->plugin_paths[0]);
}

TEST_F(ExperimentTest, EffectiveConfigRoundTripsThroughTheLoader) {
  auto e = loadExperiment(write("planners:\n  A: {plugin: template, length_m: 4}\n"), host_);
  ASSERT_TRUE(e.hasValue());
  const std::string text = effectiveConfigText(*e);
  EXPECT_NE(text.find("step_m: 0.5"), std::string::npos) << text;
  auto again = loadExperiment(write(text), host_);
  ASSERT_TRUE(again.hasValue()) << again.status().message();
  EXPECT_DOUBLE_EQ(again->planners[0].params["length_m"].as<double>(), 4.0);
}

}  // namespace
}  // namespace orfield::config
