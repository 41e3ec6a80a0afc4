// NetworkSpec: presets, validation, the input ablation shorthands, the paper's parameter count.
#include <gtest/gtest.h>

#include "orfield/learn/field_model.hpp"
#include "orfield/learn/network_spec.hpp"

namespace orfield::learn {
namespace {

TEST(NetworkSpec, PaperNetworkHasAbout6_7MillionParameters) {
  const long n = parameterCount(NetworkSpec::paper());
  EXPECT_NEAR(static_cast<double>(n), 6.70e6, 0.05e6) << n;
}

TEST(NetworkSpec, LeanDefaultIsSmallAndReadsAllSixChannels) {
  const NetworkSpec s = NetworkSpec::lean();
  EXPECT_EQ(s.inputChannels(), 6);
  EXPECT_LT(parameterCount(s), 200000);
  EXPECT_EQ(s.sideMultiple(), 16);
}

TEST(NetworkSpec, ArchitectureNamePicksItsDefaults) {
  YAML::Node n = YAML::Load("{architecture: salsanext}");
  auto s = NetworkSpec::fromYaml(n);
  ASSERT_TRUE(s) << s.status().toString();
  EXPECT_EQ(s->base_channels, 32);
  EXPECT_EQ(s->downsample, 1);
  EXPECT_EQ(s->depth, 4);
  auto t = NetworkSpec::fromYaml(YAML::Load("{architecture: salsanext, base_channels: 16}"));
  ASSERT_TRUE(t);
  EXPECT_EQ(t->base_channels, 16);
  EXPECT_EQ(t->depth, 4);
}

TEST(NetworkSpec, InputShorthandsGiveThePaperAblation) {
  auto no_distance = NetworkSpec::fromYaml(YAML::Load("{inputs: -distance}"));
  ASSERT_TRUE(no_distance);
  EXPECT_EQ(no_distance->inputChannels(), 5);
  EXPECT_FALSE(no_distance->reads(InputGroup::kDistance));
  EXPECT_EQ(no_distance->channelIndices(), (std::vector<int>{0, 1, 2, 3, 4}));
  auto no_initial = NetworkSpec::fromYaml(YAML::Load("{inputs: -initial}"));
  ASSERT_TRUE(no_initial);
  EXPECT_EQ(no_initial->channelIndices(), (std::vector<int>{0, 1, 2, 5}));
  auto list = NetworkSpec::fromYaml(YAML::Load("{inputs: [distance, bev]}"));
  ASSERT_TRUE(list);
  EXPECT_EQ(list->channelIndices(), (std::vector<int>{5, 0, 1, 2}));
}

TEST(NetworkSpec, BadValuesNameTheKey) {
  auto a = NetworkSpec::fromYaml(YAML::Load("{base_channels: 6}"));
  ASSERT_FALSE(a);
  EXPECT_NE(a.status().message().find("base_channels"), std::string::npos);
  auto b = NetworkSpec::fromYaml(YAML::Load("{architecture: resnet}"));
  ASSERT_FALSE(b);
  EXPECT_NE(b.status().message().find("resnet"), std::string::npos);
  auto c = NetworkSpec::fromYaml(YAML::Load("{inputs: [bev, lidar]}"));
  ASSERT_FALSE(c);
  EXPECT_NE(c.status().message().find("lidar"), std::string::npos);
  auto d = NetworkSpec::fromYaml(YAML::Load("{widht: 3}"));
  ASSERT_FALSE(d);
  EXPECT_NE(d.status().message().find("widht"), std::string::npos);
  auto e = NetworkSpec::fromYaml(YAML::Load("{inputs: [bev, bev]}"));
  ASSERT_FALSE(e);
  EXPECT_NE(e.status().message().find("twice"), std::string::npos);
}

}  // namespace
}  // namespace orfield::learn
