// Uniform filter and 2 x 2 downsampling of fields.
#include <gtest/gtest.h>

#include "orfield/plan/field_filters.hpp"

namespace {

using orfield::core::GridGeometry;
using orfield::core::OrField;

TEST(FieldFilters, UniformFilterAveragesWithoutRenormalising) {
  const auto g = GridGeometry::centred(1.0, 9, 9);
  OrField field(g);
  for (int r = 0; r < 9; ++r) {
    for (int c = 0; c < 9; ++c)
      field.at({r, c}) = c < 4 ? Eigen::Vector2f(1, 0) : Eigen::Vector2f(0, 1);
  }
  auto out = orfield::plan::uniformFilter(field, 3);
  ASSERT_TRUE(out.hasValue());
  // Column 4 sees columns 3, 4, 5: one third (1, 0), two thirds (0, 1).
  EXPECT_NEAR(out->at({4, 4}).x(), 1.0 / 3, 1e-6);
  EXPECT_NEAR(out->at({4, 4}).y(), 2.0 / 3, 1e-6);
  EXPECT_LT(out->at({4, 4}).norm(), 0.99f);
  // Edges replicate ("nearest"): a uniform region stays exactly uniform up to the border.
  EXPECT_NEAR(out->at({0, 0}).x(), 1.0, 1e-6);
  EXPECT_TRUE(out->validate().isOk());
}

TEST(FieldFilters, UniformFilterRejectsEvenSizes) {
  const auto g = GridGeometry::centred(1.0, 4, 4);
  const auto out = orfield::plan::uniformFilter(OrField(g), 4);
  ASSERT_FALSE(out.hasValue());
  EXPECT_NE(out.status().message().find("size = 4"), std::string::npos);
}

TEST(FieldFilters, DownsamplingKeepsTheMetricExtent) {
  const auto g = GridGeometry::centred(0.16, 400, 400);
  const OrField half = orfield::plan::downsampleField2(OrField::uniform(g, {0.f, 1.f}));
  EXPECT_EQ(half.geometry().rows, 200);
  EXPECT_DOUBLE_EQ(half.geometry().resolution_m, 0.32);
  EXPECT_EQ(half.geometry().cellOf({10.0, -3.0}).row, g.cellOf({10.0, -3.0}).row / 2);
  EXPECT_NEAR(half.at({7, 9}).y(), 1.0, 1e-6);
}

}  // namespace
