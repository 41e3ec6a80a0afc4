#include "orfield/core/or_field.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace orfield::core {
namespace {

TEST(OrField, UniformFieldIsClampedToUnitLength) {
  const OrField f = OrField::uniform(GridGeometry::centred(0.5, 10, 10), {3.f, 4.f});
  EXPECT_NEAR(f.strength({5, 5}), 1.f, 1e-6);
  EXPECT_TRUE(f.validate().isOk());
}

TEST(OrField, BilinearSampleInterpolatesBetweenCellCentres) {
  const GridGeometry g = GridGeometry::centred(1.0, 4, 4);
  OrField f(g);
  f.at({1, 1}) = {1.f, 0.f};
  f.at({1, 2}) = {0.f, 1.f};
  const Eigen::Vector2d a = g.centreOf({1, 1}), b = g.centreOf({1, 2});
  EXPECT_TRUE(f.sample(a).isApprox(Eigen::Vector2f(1.f, 0.f)));
  EXPECT_TRUE(f.sample(0.5 * (a + b)).isApprox(Eigen::Vector2f(0.5f, 0.5f)));
  // Far outside the grid the nearest edge value is used, never garbage.
  EXPECT_TRUE(f.sample({100.0, 0.0}).allFinite());
}

TEST(OrField, ValidateRejectsNaNAndTooLongVectors) {
  OrField f(GridGeometry::centred(1.0, 3, 3));
  f.at({2, 1}) = {std::nanf(""), 0.f};
  EXPECT_NE(f.validate().message().find("(2, 1)"), std::string::npos);
  f.at({2, 1}) = {1.5f, 0.f};
  EXPECT_NE(f.validate().message().find("> 1"), std::string::npos);
  EXPECT_FALSE(OrField().validate().isOk());
}

}  // namespace
}  // namespace orfield::core
