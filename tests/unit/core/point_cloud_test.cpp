#include "orfield/core/point_cloud.hpp"

#include <gtest/gtest.h>

namespace orfield::core {
namespace {

TEST(PointCloud, LabelsMustMatchThePointCount) {
  PointCloud c;
  c.points.resize(3);
  EXPECT_TRUE(c.validate().isOk());
  c.labels = {40, 40};
  EXPECT_NE(c.validate().message().find("3 points but 2 labels"), std::string::npos);
}

TEST(PointCloud, SemanticClassIsTheLowerSixteenBits) {
  EXPECT_EQ(PointCloud::semanticClass((7u << 16) | 40u), 40);
}

}  // namespace
}  // namespace orfield::core
