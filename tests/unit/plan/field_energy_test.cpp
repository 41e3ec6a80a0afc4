// Field energy: per-cell values of the sector-area reading, sums over crossed cells, clamping.
#include <gtest/gtest.h>

#include <cmath>

#include "orfield/plan/field_energy.hpp"

namespace {

using orfield::core::GridGeometry;
using orfield::core::OrField;
using orfield::plan::cellEnergy;
using orfield::plan::FieldEnergy;

TEST(FieldEnergy, CellEnergyIsTheNormalisedSectorArea) {
  const Eigen::Vector2f ahead(1.f, 0.f);
  EXPECT_NEAR(cellEnergy(ahead, {1.0, 0.0}), 0.0, 1e-7);
  EXPECT_NEAR(cellEnergy(ahead, {0.0, 1.0}), 0.5, 1e-7);
  EXPECT_NEAR(cellEnergy(ahead, {-1.0, 0.0}), 1.0, 1e-7);
  const Eigen::Vector2d d45(std::sqrt(0.5), std::sqrt(0.5));
  EXPECT_NEAR(cellEnergy(ahead, d45), 0.25, 1e-7);
}

TEST(FieldEnergy, WeakFieldsBlendTowardsNoOpinion) {
  // e = 1 - m (1 - theta/pi): half strength, perpendicular -> 1 - 0.5 * 0.5.
  EXPECT_NEAR(cellEnergy({0.5f, 0.f}, {0.0, 1.0}), 0.75, 1e-7);
  EXPECT_DOUBLE_EQ(cellEnergy({0.f, 0.f}, {1.0, 0.0}), 1.0);
}

TEST(FieldEnergy, AcosIsClampedAndAccurate) {
  for (double x = -1.0; x <= 1.0; x += 1e-3) {
    EXPECT_NEAR(orfield::plan::clampedAcos(x), std::acos(x), 2e-7) << x;
  }
  EXPECT_DOUBLE_EQ(orfield::plan::clampedAcos(1.0000001), 0.0);
  EXPECT_NEAR(orfield::plan::clampedAcos(-1.0000001), M_PI, 1e-7);
  // Slightly over-long fields (float rounding) never give NaN.
  EXPECT_FALSE(std::isnan(cellEnergy({1.00001f, 0.f}, {1.0, 0.0})));
}

TEST(FieldEnergy, SumsTheCellsCrossedAfterTheFirst) {
  const auto g = GridGeometry::centred(1.0, 20, 20);
  const OrField field = OrField::uniform(g, {0.f, 1.f});  // points left
  const FieldEnergy energy(field);
  // 5 m straight ahead from the middle of a cell: 5 more cells, each perpendicular (0.5).
  EXPECT_NEAR(energy.segment({0.5, 0.5}, {5.5, 0.5}), 2.5, 1e-6);
  // The same distance to the left: aligned, 0.
  EXPECT_NEAR(energy.segment({0.5, 0.5}, {0.5, 5.5}), 0.0, 1e-7);
  // Backwards along the field: 1 per cell.
  EXPECT_NEAR(energy.segment({0.5, 0.5}, {0.5, -3.5}), 4.0, 1e-7);
}

TEST(FieldEnergy, APathIsTheSumOfItsSegmentsWithJunctionCellsCountedOnce) {
  const auto g = GridGeometry::centred(1.0, 20, 20);
  const OrField field = OrField::uniform(g, {1.f, 0.f});
  const FieldEnergy energy(field);
  orfield::core::Path path{{{0.5, 0.5}, {3.5, 0.5}, {3.5, 3.5}}};
  // Leg 1: 3 aligned cells (0); leg 2: 3 perpendicular cells (1.5). The corner cell once.
  EXPECT_NEAR(energy.path(path), 1.5, 1e-7);
  EXPECT_NEAR(energy.path(path),
              energy.segment(path.points[0], path.points[1]) +
                  energy.segment(path.points[1], path.points[2]),
              1e-12);
}

TEST(FieldEnergy, CellsOutsideTheGridCountOne) {
  const auto g = GridGeometry::centred(1.0, 4, 4);
  const OrField field = OrField::uniform(g, {1.f, 0.f});
  const FieldEnergy energy(field);
  // From the ego 6 m ahead: 2 cells inside (aligned: 0), then 4 outside (1 each).
  EXPECT_NEAR(energy.segment({0.0, 0.5}, {6.0, 0.5}), 4.0, 1e-7);
}

TEST(FieldEnergy, EarlyExitReturnsMoreThanTheBound) {
  const auto g = GridGeometry::centred(1.0, 40, 40);
  const OrField field = OrField::uniform(g, {-1.f, 0.f});
  const FieldEnergy energy(field);
  const double e = energy.segment({0.5, 0.5}, {15.5, 0.5}, 3.0);
  EXPECT_GT(e, 3.0);
  EXPECT_LT(e, 15.0);
}

TEST(FieldEnergy, ObstacleCostAddsPerBlockedCell) {
  const auto g = GridGeometry::centred(1.0, 20, 20);
  const OrField field = OrField::uniform(g, {1.f, 0.f});
  orfield::core::Grid<std::uint8_t> free(g, 1);
  free.at(g.cellOf({2.5, 0.5})) = 0;
  const FieldEnergy energy(field, {2.0, &free});
  EXPECT_NEAR(energy.segment({0.5, 0.5}, {5.5, 0.5}), 2.0, 1e-7);
}

TEST(FieldEnergy, PlanningFieldValidationNamesTheProblem) {
  EXPECT_FALSE(orfield::plan::validatePlanningField(nullptr).isOk());
  OrField empty;
  EXPECT_NE(orfield::plan::validatePlanningField(&empty).message().find("empty"),
            std::string::npos);
  const auto g = GridGeometry::centred(1.0, 8, 8);
  OrField zero(g);
  EXPECT_NE(orfield::plan::validatePlanningField(&zero).message().find("zero"), std::string::npos);
  OrField nan_field = OrField::uniform(g, {1.f, 0.f});
  nan_field.at({3, 4}) = {std::nanf(""), 0.f};
  const auto st = orfield::plan::validatePlanningField(&nan_field);
  EXPECT_NE(st.message().find("(3, 4)"), std::string::npos) << st.message();
  EXPECT_TRUE(orfield::plan::validatePlanningField(&nan_field).code() ==
              orfield::core::StatusCode::kInvalidArgument);
}

}  // namespace
