#include "orfield/config/yaml_util.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace orfield::config {
namespace {

TEST(YamlUtil, MalformedYamlNamesFileLineAndColumn) {
  auto node = loadYamlString("a: 1\nb: [1, 2\n", "broken.yaml");
  ASSERT_FALSE(node.hasValue());
  EXPECT_EQ(node.status().code(), core::StatusCode::kParseError);
  EXPECT_NE(node.status().message().find("broken.yaml:"), std::string::npos)
      << node.status().message();
}

TEST(YamlUtil, ARepeatedKeyIsAnErrorNamingBothLines) {
  const std::string text =
      "planners:\n"
      "  Bez: {plugin: field_bezier}\n"
      "  RRT: {plugin: field_rrt_star}\n"
      "  Bez: {plugin: ceres_smoothed}\n";
  auto node = loadYamlString(text, "exp.yaml");
  ASSERT_FALSE(node.hasValue());
  EXPECT_EQ(node.status().code(), core::StatusCode::kParseError);
  EXPECT_NE(node.status().message().find("exp.yaml:4: duplicate key 'Bez' (first at line 2)"),
            std::string::npos)
      << node.status().message();
  // Nested in a list of maps, and the same key in two different maps is fine.
  EXPECT_FALSE(loadYamlString("towns:\n  - {seed: 1, seed: 2}\n", "t.yaml").hasValue());
  EXPECT_TRUE(loadYamlString("a: {x: 1}\nb: {x: 2}\n", "ok.yaml").hasValue());
}

TEST(YamlUtil, AKeyThatIsNotANameIsAnErrorNamingItsLine) {
  // Found by fuzz_param_schema: `? ` with nothing after it is an empty key, and every reader's
  // kv.first.as<std::string>() threw from deep inside validation.
  const auto empty = loadYamlString("a: 1\n? \n", "k.yaml");
  ASSERT_FALSE(empty.hasValue());
  // (yaml-cpp marks an empty key where the next token starts, here line 3.)
  EXPECT_NE(empty.status().message().find("k.yaml:3: a key must be a name, this one is empty"),
            std::string::npos)
      << empty.status().message();
  const auto list = loadYamlString("params:\n  ? [a, b]\n  : 1\n", "k.yaml");
  ASSERT_FALSE(list.hasValue());
  EXPECT_NE(list.status().message().find("k.yaml:2: a key must be a name, this one is a list"),
            std::string::npos)
      << list.status().message();
  EXPECT_FALSE(loadYamlString("- {? {x: 1} : 2}\n", "k.yaml").hasValue());
  EXPECT_TRUE(loadYamlString("? a\n: 1\n'quoted key': 2\n3: 4\n", "k.yaml").hasValue());
}

TEST(YamlUtil, MissingAndEmptyFilesAreClearErrors) {
  auto missing = loadYamlFile("/nonexistent/experiment.yaml");
  EXPECT_EQ(missing.status().code(), core::StatusCode::kNotFound);
  const std::string empty = ::testing::TempDir() + "orfield_empty.yaml";
  std::ofstream(empty) << "";
  auto e = loadYamlFile(empty);
  ASSERT_FALSE(e.hasValue());
  EXPECT_NE(e.status().message().find("empty"), std::string::npos);
}

TEST(YamlUtil, DeepMergeOverlaysMapsAndReplacesListsWithoutTouchingTheBase) {
  const YAML::Node base = YAML::Load("{a: 1, m: {x: 1, y: 2}, l: [1, 2, 3]}");
  const YAML::Node over = YAML::Load("{m: {y: 5, z: 6}, l: [9], b: true}");
  const YAML::Node merged = deepMerge(base, over);
  EXPECT_EQ(merged["a"].as<int>(), 1);
  EXPECT_EQ(merged["m"]["x"].as<int>(), 1);
  EXPECT_EQ(merged["m"]["y"].as<int>(), 5);
  EXPECT_EQ(merged["m"]["z"].as<int>(), 6);
  EXPECT_EQ(merged["l"].size(), 1u);
  EXPECT_TRUE(merged["b"].as<bool>());
  EXPECT_EQ(base["m"]["y"].as<int>(), 2);
}

TEST(YamlUtil, EditDistanceCountsEdits) {
  EXPECT_EQ(editDistance("iterations", "iteratons"), 1u);
  EXPECT_EQ(editDistance("", "abc"), 3u);
  EXPECT_EQ(editDistance("same", "same"), 0u);
}

}  // namespace
}  // namespace orfield::config
