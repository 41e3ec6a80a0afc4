// Hand-computed values for both metric definitions. A straight ground truth along +x and a
// straight plan at angle theta give circle samples rho_k (cos theta, sin theta), so
// d_k = 2 rho_k sin(theta / 2); with rho_k = k r / 20 the sums below follow in closed form.
#include "orfield/eval/metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace orfield::eval {
namespace {

core::Path line(double angle, double length, double step = 0.5) {
  core::Path p;
  for (double s = 0.0; s <= length + 1e-9; s += step)
    p.points.emplace_back(s * std::cos(angle), s * std::sin(angle));
  return p;
}

MetricParams paper() { return {}; }
MetricParams arcLength() {
  MetricParams p;
  p.definition = MetricDefinition::kArcLength;
  return p;
}

TEST(PaperMetrics, StraightPlanAtAnAngleMatchesTheClosedForm) {
  const core::Path gt = line(0.0, 30.0, 1.0);
  // theta = 0.2: d_k = rho_k * 2 sin(0.1); sum of rho_k (k = 0..20, r = 10) = 105.
  const MetricResult m = evaluateAtRadius(line(0.2, 30.0), gt, 10.0, paper());
  ASSERT_TRUE(m.evaluated);
  EXPECT_NEAR(m.ade_m, 105.0 * 2 * std::sin(0.1) / 21.0, 1e-6);  // 0.99833: origin term included
  EXPECT_NEAR(m.fde_m, 20.0 * std::sin(0.1), 1e-6);
  EXPECT_EQ(m.hit_rate, 1.0);  // max 1.997 < 2
  EXPECT_NEAR(m.coverage, 1.0, 1e-12);
}

TEST(PaperMetrics, CoverageIsTheIouOfSamplesWithinTwoMetres) {
  const core::Path gt = line(0.0, 30.0, 1.0);
  // theta = 0.3: d_k <= 2 for rho_k <= 6.69, i.e. k = 0..13: n = 14, IoU = 14 / (42 - 14).
  const MetricResult m = evaluateAtRadius(line(0.3, 30.0), gt, 10.0, paper());
  EXPECT_NEAR(m.coverage, 0.5, 1e-12);
  EXPECT_EQ(m.hit_rate, 0.0);
  EXPECT_NEAR(m.ade_m, 10.0 * std::sin(0.15), 1e-6);
}

TEST(PaperMetrics, RadiusShrinksToAShortGroundTruth) {
  // The ground truth stops at 6 m: the paper compares on circles up to 6 m only, so a plan that
  // follows it and then turns away still scores zero.
  core::Path plan = line(0.0, 6.0);
  plan.points.emplace_back(6.0, 5.0);
  const MetricResult m = evaluateAtRadius(plan, line(0.0, 6.0, 1.0), 10.0, paper());
  ASSERT_TRUE(m.evaluated);
  EXPECT_NEAR(m.ade_m, 0.0, 1e-9);
  EXPECT_NEAR(m.fde_m, 0.0, 1e-9);
}

TEST(PaperMetrics, PlanIsTrimmedAt992mAndExtendedStraight) {
  const core::Path trimmed = trimAtRadius(line(0.0, 30.0), 9.92);
  EXPECT_NEAR(trimmed.points.back().x(), 9.92, 1e-9);
  // A 5 m plan is extended straight to the outer circle instead of being penalised.
  const MetricResult m = evaluateAtRadius(line(0.0, 5.0), line(0.0, 30.0, 1.0), 10.0, paper());
  EXPECT_NEAR(m.ade_m, 0.0, 1e-9);
}

TEST(PaperMetrics, EmptyPlanBecomesTheEgoPoint) {
  const MetricResult m = evaluateAtRadius(core::Path{}, line(0.0, 30.0, 1.0), 10.0, paper());
  ASSERT_TRUE(m.evaluated);
  // Degenerate prediction: 21 zero points against GT samples at k/2 m: ADE = 105 / 21 = 5.
  EXPECT_NEAR(m.ade_m, 5.0, 1e-9);
  EXPECT_NEAR(m.fde_m, 10.0, 1e-9);
}

TEST(ArcLengthMetrics, StraightPlanAtAnAngleMatchesTheClosedForm) {
  // Stations s_k = k/2, k = 1..20: mean of s_k * 2 sin(theta/2) = 10.5 * 2 sin(theta/2) / 2.
  const MetricResult m = evaluateAtRadius(line(0.3, 30.0), line(0.0, 30.0, 1.0), 10.0, arcLength());
  ASSERT_TRUE(m.evaluated);
  EXPECT_NEAR(m.ade_m, 10.5 * std::sin(0.15), 1e-6);
  EXPECT_NEAR(m.fde_m, 20.0 * std::sin(0.15), 1e-6);
  EXPECT_NEAR(m.coverage, 13.0 / 20.0, 1e-12);  // s_k <= 6.69 for k <= 13
  EXPECT_EQ(m.hit_rate, 0.0);
}

TEST(ArcLengthMetrics, ShortGroundTruthIsSkippedWithAReason) {
  const MetricResult m = evaluateAtRadius(line(0.0, 30.0), line(0.0, 6.0, 1.0), 10.0, arcLength());
  EXPECT_FALSE(m.evaluated);
  EXPECT_NE(m.skip_reason.find("shorter than R"), std::string::npos);
}

TEST(ArcLengthMetrics, PlanThatStopsShortHoldsItsLastPoint) {
  // A 5 m plan: stations beyond 5 m stay at (5, 0): d = s - 5 for s > 5.
  const MetricResult m = evaluateAtRadius(line(0.0, 5.0), line(0.0, 30.0, 1.0), 10.0, arcLength());
  ASSERT_TRUE(m.evaluated);
  EXPECT_NEAR(m.fde_m, 5.0, 1e-9);
  double sum = 0.0;
  for (int k = 11; k <= 20; ++k) sum += k * 0.5 - 5.0;
  EXPECT_NEAR(m.ade_m, sum / 20.0, 1e-9);
}

TEST(Metrics, ParamsValidateNamesTheValue) {
  MetricParams p;
  p.samples = 0;
  EXPECT_NE(p.validate().message().find("samples = 0"), std::string::npos);
  EXPECT_FALSE(parseMetricDefinition("l2").hasValue());
  EXPECT_EQ(parseMetricDefinition("arc_length").value(), MetricDefinition::kArcLength);
}

}  // namespace
}  // namespace orfield::eval
