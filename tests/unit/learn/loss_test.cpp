// The wrapped L1 loss of the method reference §4.4, against hand-computed values: the angular
// difference is wrapped into [-1, 1] half-turns before the absolute value, so +-180 deg meet.
#include <gtest/gtest.h>

#include "orfield/learn/field_model.hpp"

namespace orfield::learn {
namespace {

TEST(WrappedL1Loss, EqualAnglesCostNothing) {
  EXPECT_DOUBLE_EQ(wrappedL1Loss({0.3f, -0.7f}, {0.3f, -0.7f}, {1.f, 1.f}), 0.0);
}

TEST(WrappedL1Loss, QuarterTurnCostsAHalf) {
  EXPECT_NEAR(wrappedL1Loss({0.5f}, {0.f}, {1.f}), 0.5, 1e-6);
}

TEST(WrappedL1Loss, WrapsAroundHalfATurn) {
  // +170 deg vs -170 deg are 20 deg apart: 20 / 180 half-turns, not 340 / 180.
  EXPECT_NEAR(wrappedL1Loss({170.f / 180.f}, {-170.f / 180.f}, {1.f}), 20.0 / 180.0, 1e-6);
  // 0.9 vs -0.9 half-turns: 0.2 apart.
  EXPECT_NEAR(wrappedL1Loss({0.9f}, {-0.9f}, {1.f}), 0.2, 1e-6);
  // A full turn is no difference.
  EXPECT_NEAR(wrappedL1Loss({1.5f}, {-0.5f}, {1.f}), 0.0, 1e-6);
  // Opposite directions cost the most: 1.
  EXPECT_NEAR(wrappedL1Loss({0.25f}, {-0.75f}, {1.f}), 1.0, 1e-6);
}

TEST(WrappedL1Loss, AveragesOverMaskedCellsOnly) {
  // Cells: 0.5 (masked), 0.2 (masked), 0.9 (not masked): (0.5 + 0.2) / 2.
  EXPECT_NEAR(wrappedL1Loss({0.5f, 0.2f, 0.9f}, {0.f, 0.f, 0.f}, {1.f, 1.f, 0.f}), 0.35, 1e-6);
}

TEST(WrappedL1Loss, NoMaskedCellIsZeroNotNaN) {
  EXPECT_EQ(wrappedL1Loss({0.5f}, {0.f}, {0.f}), 0.0);
}

TEST(ApplyOffset, RotatesTheInitialFieldByPiTimesDelta) {
  const core::GridGeometry g = core::GridGeometry::centred(1.0, 1, 3);
  const core::OrField init = core::OrField::uniform(g, {1.f, 0.f});
  const core::OrField f = applyOffset(init, {0.f, 0.5f, -1.f});
  EXPECT_NEAR(f.at({0, 0}).x(), 1.f, 1e-6);
  EXPECT_NEAR(f.at({0, 1}).y(), 1.f, 1e-6);   // +90 deg: to the left
  EXPECT_NEAR(f.at({0, 2}).x(), -1.f, 1e-6);  // 180 deg
  EXPECT_NEAR(f.at({0, 2}).norm(), 1.f, 1e-6);
}

}  // namespace
}  // namespace orfield::learn
