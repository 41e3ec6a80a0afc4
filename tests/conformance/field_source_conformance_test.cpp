// Field-source conformance: every field_source plugin of the build, configured with its
// defaults, answers on a straight road with a field on the observation's grid (any geometry),
// valid (finite, |v| <= 1), deterministic, and pointing along the road ahead of the ego.
#include <gtest/gtest.h>

#include "conformance_util.hpp"

namespace orfield::conformance {
namespace {

class FieldSourceConformance : public ::testing::TestWithParam<std::string> {
 protected:
  std::shared_ptr<plugin::FieldSource> create() {
    auto source = host().createFieldSource(GetParam(), defaultContext(GetParam()));
    EXPECT_TRUE(source.hasValue()) << source.status().toString();
    return source ? source.value() : nullptr;
  }
};

// Sources with a `model` parameter (learned fields) are bound to their model's grid.
bool isModelBound(const std::string& type) {
  const plugin::PluginInfo& i = info(type);
  if (!i.schema) return false;
  return std::any_of(i.schema->params.begin(), i.schema->params.end(),
                     [](const config::ParamSpec& p) { return p.name == "model"; });
}

core::Observation withFullObservation(core::Observation obs) {
  obs.full_free_space = obs.free_space;
  return obs;
}

TEST_P(FieldSourceConformance, StraightRoadGivesAValidForwardFieldOnTheObservationGrid) {
  if (hasRequiredParams(GetParam())) GTEST_SKIP() << GetParam() << " needs required parameters";
  auto source = create();
  ASSERT_TRUE(source);
  const core::Observation obs = withFullObservation(straightRoadObservation());
  core::OrField field;
  const core::Status st = source->compute(obs, &field);
  ASSERT_TRUE(st.isOk()) << st.toString();
  ASSERT_EQ(field.geometry(), obs.geometry);
  ASSERT_TRUE(field.validate().isOk()) << field.validate().toString();
  for (double x : {2.0, 8.0, 15.0}) {
    const Eigen::Vector2f v = field.at(obs.geometry.cellOf({x, 0.5}));
    EXPECT_GT(v.x(), 0.5f) << "at x = " << x << ": " << v.transpose();
  }
}

TEST_P(FieldSourceConformance, SameObservationGivesTheSameField) {
  if (hasRequiredParams(GetParam())) GTEST_SKIP() << GetParam() << " needs required parameters";
  auto source = create();
  ASSERT_TRUE(source);
  const core::Observation obs = withFullObservation(straightRoadObservation());
  core::OrField a, b;
  ASSERT_TRUE(source->compute(obs, &a).isOk());
  ASSERT_TRUE(source->compute(obs, &b).isOk());
  EXPECT_EQ(a.vectors().values(), b.vectors().values());
}

TEST_P(FieldSourceConformance, FollowsTheObservationGeometry) {
  if (hasRequiredParams(GetParam())) GTEST_SKIP() << GetParam() << " needs required parameters";
  auto source = create();
  ASSERT_TRUE(source);
  core::Observation obs;
  obs.geometry = core::GridGeometry::centred(0.32, 120, 90);
  obs.bev = core::Grid<std::array<float, 3>>(obs.geometry, {0.f, 0.f, 0.f});
  obs.free_space = core::Grid<std::uint8_t>(obs.geometry, 1);
  obs.full_free_space = obs.free_space;
  for (double x = -10.0; x <= 18.0; x += 0.5) obs.route_window.points.emplace_back(x, 0.0);
  obs.curve = obs.route_window;
  obs.initial_field = core::OrField::uniform(obs.geometry, {1.f, 0.f});
  obs.distance_map = core::Grid<float>(obs.geometry, 1.f);
  core::OrField field;
  const core::Status st = source->compute(obs, &field);
  if (isModelBound(GetParam()) && !st.isOk()) {
    // A learned source runs on its model's grid only: the refusal names both grids.
    EXPECT_NE(st.message().find("120 x 90"), std::string::npos) << st.message();
    EXPECT_NE(st.message().find("400 x 400"), std::string::npos) << st.message();
    return;
  }
  ASSERT_TRUE(st.isOk()) << st.toString();
  EXPECT_EQ(field.geometry(), obs.geometry);
  EXPECT_TRUE(field.validate().isOk());
}

std::vector<std::string> fieldSources() {
  return builtPluginTypes(plugin::PluginKind::kFieldSource);
}

INSTANTIATE_TEST_SUITE_P(AllFieldSources, FieldSourceConformance,
                         ::testing::ValuesIn(fieldSources()), testName);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(FieldSourceConformance);

}  // namespace
}  // namespace orfield::conformance
