#include "orfield/config/param_sets.hpp"

#include <gtest/gtest.h>

#include "orfield/config/yaml_util.hpp"

namespace orfield::config {
namespace {

const char* kSchema = R"(
parameters:
  profile:
    type: string
    default: small
    enum: [small, big, none, custom]
    description: size preset
    sets:
      small: {step_m: 1.0, coarse: false}
      big: {step_m: 2.5, coarse: true}
      none: {step_m: ~, coarse: ~}
  step_m: {type: double, default: 1.0, min: 0.1, max: 10, description: "step [m]"}
  coarse: {type: bool, default: false, description: coarse search}
  iterations: {type: int, default: 10, description: samples}
)";

struct Loaded {
  std::shared_ptr<const ParamSchema> schema;
  ParamSets sets;
};

Loaded load(const std::string& text = kSchema) {
  auto schema = ParamSchema::parse(text, "test schema");
  EXPECT_TRUE(schema.hasValue()) << schema.status().message();
  auto sets = parseParamSets(text, *schema.value(), "test schema");
  EXPECT_TRUE(sets.hasValue()) << sets.status().message();
  return {schema.value(), sets.hasValue() ? sets.value() : ParamSets{}};
}

// The effective parameters of `user_yaml`, and the issues applying the sets found.
std::pair<YAML::Node, std::vector<ValidationIssue>> effective(const std::string& user_yaml) {
  const Loaded l = load();
  const YAML::Node user = YAML::Load(user_yaml);
  YAML::Node params = deepMerge(l.schema->defaults(), user);
  auto issues = applyParamSets(l.sets, *l.schema, user, params, "exp.yaml", "planners.P");
  return {params, issues};
}

TEST(ParamSets, TheChosenValueSetsItsKeys) {
  auto [params, issues] = effective("{profile: big}");
  EXPECT_TRUE(issues.empty());
  EXPECT_DOUBLE_EQ(params["step_m"].as<double>(), 2.5);
  EXPECT_TRUE(params["coarse"].as<bool>());
  EXPECT_EQ(params["iterations"].as<int>(), 10);
}

TEST(ParamSets, TheDefaultValueAppliesToo) {
  auto [params, issues] = effective("{}");
  EXPECT_TRUE(issues.empty());
  EXPECT_DOUBLE_EQ(params["step_m"].as<double>(), 1.0);
}

TEST(ParamSets, NullLeavesTheKeyOut) {
  auto [params, issues] = effective("{profile: none}");
  EXPECT_TRUE(issues.empty());
  EXPECT_FALSE(params["step_m"]);
  EXPECT_FALSE(params["coarse"]);
  EXPECT_TRUE(params["iterations"]);
}

TEST(ParamSets, AValueWithoutSetsChangesNothing) {
  auto [params, issues] = effective("{profile: custom, step_m: 3.0}");
  EXPECT_TRUE(issues.empty());
  EXPECT_DOUBLE_EQ(params["step_m"].as<double>(), 3.0);
}

TEST(ParamSets, AnotherValueForASetKeyIsAnErrorNamingKeyAndLine) {
  auto [params, issues] = effective("profile: big\nstep_m: 3.0\n");
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].key_path, "planners.P.step_m");
  EXPECT_EQ(issues[0].where, "exp.yaml:2:9");
  EXPECT_EQ(issues[0].message, "set to 2.5 by profile big; use profile: custom to choose it");
}

TEST(ParamSets, TheSetValueWrittenAgainIsAccepted) {
  auto [params, issues] = effective("{profile: big, step_m: 2.50, coarse: yes}");
  EXPECT_TRUE(issues.empty()) << issuesToStatus(issues).message();
}

TEST(ParamSets, AnUnusedKeyIsAnErrorUnlessItHoldsTheDefault) {
  EXPECT_TRUE(effective("{profile: none, step_m: 1.0}").second.empty());
  auto issues = effective("{profile: none, step_m: 2.0}").second;
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].message, "not used by profile none; use profile: custom to choose it");
}

void expectBadSets(const std::string& sets_yaml, const std::string& needle) {
  const std::string text =
      "parameters:\n"
      "  mode: {type: string, default: a, enum: [a, b], description: m,\n"
      "         sets: " +
      sets_yaml +
      "}\n"
      "  label: {type: string, default: x, description: l}\n"
      "  step_m: {type: double, default: 1.0, max: 5, description: s}\n";
  auto schema = ParamSchema::parse(text, "test schema");
  ASSERT_TRUE(schema.hasValue()) << schema.status().message();
  auto sets = parseParamSets(text, *schema.value(), "test schema");
  ASSERT_FALSE(sets.hasValue()) << sets_yaml;
  EXPECT_NE(sets.status().message().find(needle), std::string::npos) << sets.status().message();
}

TEST(ParamSets, BadSetsAreSchemaErrors) {
  expectBadSets("{c: {step_m: 2.0}}", "mode.sets.c: 'c' is not in the enum");
  expectBadSets("{a: {steps: 2.0}}", "mode.sets.a.steps: not a scalar parameter");
  expectBadSets("{a: {mode: b}}", "mode.sets.a.mode: not a scalar parameter");
  expectBadSets("{a: {step_m: 9.0}}", "out of range");
  expectBadSets("{a: 3}", "mode.sets.a: must be a map");
  auto schema = ParamSchema::parse(
      "parameters:\n  label: {type: string, default: x, description: l, sets: {x: {}}}\n", "s");
  ASSERT_TRUE(schema.hasValue());
  EXPECT_FALSE(
      parseParamSets("parameters:\n  label: {type: string, default: x, description: l, sets: {x: "
                     "{}}}\n",
                     *schema.value(), "s")
          .hasValue());
}

TEST(ParamSets, SetsAreOnlyAllowedAtTheTopLevel) {
  auto schema = ParamSchema::parse(R"(
parameters:
  inner:
    type: map
    description: nested
    parameters:
      mode: {type: string, default: a, enum: [a], description: m, sets: {a: {}}}
)",
                                   "s");
  ASSERT_FALSE(schema.hasValue());
  EXPECT_NE(schema.status().message().find("'sets' only at top level"), std::string::npos);
}

}  // namespace
}  // namespace orfield::config
