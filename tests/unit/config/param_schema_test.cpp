#include "orfield/config/param_schema.hpp"

#include <gtest/gtest.h>

namespace orfield::config {
namespace {

const char* kSchema = R"(
parameters:
  iterations: {type: int, default: 1000, min: 1, max: 100000, description: RRT* iterations}
  radius_m: {type: double, default: 20.0, min: 1.0, description: "planning radius [m]"}
  mode: {type: string, default: paper, enum: [paper, arc_length], description: metric}
  verbose: {type: bool, default: false, description: print more}
  weights: {type: list, items: double, default: [1.0, 2.0], min: 0, description: cost weights}
  model: {type: string, required: true, description: model file}
  ompl: {type: map, open: true, default: {}, description: forwarded to OMPL}
  cost:
    type: map
    description: cost terms
    parameters:
      w_align: {type: double, default: 1.0, min: 0, description: alignment weight}
)";

std::shared_ptr<const ParamSchema> schema() {
  auto s = ParamSchema::parse(kSchema, "test schema");
  EXPECT_TRUE(s.hasValue()) << s.status().message();
  return s.value();
}

std::vector<ValidationIssue> check(const std::string& yaml, bool required = true) {
  return schema()->validate(YAML::Load(yaml), "exp.yaml", "planners.RRT", required);
}

TEST(ParamSchema, DefaultsCarryEveryDefaultIncludingNestedMaps) {
  const YAML::Node d = schema()->defaults();
  EXPECT_EQ(d["iterations"].as<int>(), 1000);
  EXPECT_EQ(d["weights"].size(), 2u);
  EXPECT_DOUBLE_EQ(d["cost"]["w_align"].as<double>(), 1.0);
  EXPECT_FALSE(d["model"]);
}

TEST(ParamSchema, ValidBlockHasNoIssues) {
  EXPECT_TRUE(check("{iterations: 10, radius_m: 5, mode: arc_length, verbose: yes, model: m.pt, "
                    "ompl: {range: 2}, cost: {w_align: 0.5}}")
                  .empty());
}

TEST(ParamSchema, UnknownKeyIsAnErrorWithASuggestion) {
  const auto issues = check("{iteratons: 10, model: m}");
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].key_path, "planners.RRT.iteratons");
  EXPECT_NE(issues[0].message.find("did you mean 'iterations'"), std::string::npos);
  EXPECT_EQ(issues[0].where, "exp.yaml:1:2");
}

TEST(ParamSchema, WrongTypesAreErrors) {
  const auto issues =
      check("{iterations: 1.5, radius_m: far, verbose: maybe, weights: 3, model: m}");
  ASSERT_EQ(issues.size(), 4u);
  EXPECT_NE(issues[0].message.find("expected int, got '1.5'"), std::string::npos);
  EXPECT_NE(issues[1].message.find("expected double, got 'far'"), std::string::npos);
  EXPECT_NE(issues[2].message.find("expected bool"), std::string::npos);
  EXPECT_NE(issues[3].message.find("expected a list of double"), std::string::npos);
}

TEST(ParamSchema, RangeAndEnumViolationsNameTheValue) {
  const auto issues =
      check("{iterations: 0, radius_m: .nan, mode: fast, weights: [1, -2], model: m}");
  ASSERT_EQ(issues.size(), 4u);
  EXPECT_NE(issues[0].message.find("value 0 is out of range [1"), std::string::npos);
  EXPECT_NE(issues[1].message.find("not a finite number"), std::string::npos);
  EXPECT_NE(issues[2].message.find("'fast' is not one of: paper, arc_length"), std::string::npos);
  EXPECT_EQ(issues[3].key_path, "planners.RRT.weights[1]");
}

TEST(ParamSchema, NestedMapKeysAreCheckedWithTheirFullPath) {
  const auto issues = check("{model: m, cost: {w_algn: 1}}");
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].key_path, "planners.RRT.cost.w_algn");
}

TEST(ParamSchema, MissingRequiredParameterIsReported) {
  const auto issues = check("{iterations: 5}");
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].key_path, "planners.RRT.model");
  EXPECT_TRUE(check("{iterations: 5}", false).empty());
}

TEST(ParamSchema, MalformedSchemasAreRejectedWithTheirOrigin) {
  for (const char* bad :
       {"parameters: {a: {type: float, description: x}}", "parameters: {a: {type: int}}",
        "parameters: {a: {type: list, description: x}}",
        "parameters: {a: {type: int, description: x, color: red}}", "params: {}",
        "parameters: {a: [1, 2"}) {
    auto s = ParamSchema::parse(bad, "lib.so (schema)");
    ASSERT_FALSE(s.hasValue()) << bad;
    EXPECT_NE(s.status().message().find("lib.so (schema)"), std::string::npos)
        << s.status().message();
  }
}

// Found by fuzz/fuzz_param_schema (fuzz/corpus/param_schema/crash_top_level_key_not_a_scalar):
// a top-level key that is not a scalar is an error naming the schema, not an uncaught
// YAML::TypedBadConversion.
TEST(ParamSchema, ATopLevelKeyThatIsNotAScalarIsAnErrorNamingTheSchema) {
  const auto s = ParamSchema::parse("? [a, b]\n: 1\nparameters: {}\n", "lib.so schema");
  ASSERT_FALSE(s.hasValue());
  EXPECT_NE(s.status().message().find("lib.so schema"), std::string::npos) << s.status().message();
}

}  // namespace
}  // namespace orfield::config
