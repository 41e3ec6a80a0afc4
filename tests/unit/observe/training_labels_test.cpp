// Training labels: frontiers, the synthetic route, the mask, augmentation and the sample files.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <yaml-cpp/yaml.h>

#include "orfield/observe/dataset_builder.hpp"
#include "orfield/observe/dataset_format.hpp"
#include "orfield/observe/training_labels.hpp"

namespace {

using namespace orfield::observe;
namespace core = orfield::core;

// A crossroads in a 200 x 200 grid at 0.32 m: two 8 m wide roads; everything else is observed
// non-free (walls), so the frontiers are the four road ends at the grid border.
struct Crossroads {
  core::GridGeometry g = core::GridGeometry::centred(0.32, 200, 200);
  core::Grid<std::uint8_t> free{g, 0}, blind{g, 0};
  BevGrid bev{g, {0.f, 0.f, 0.f}};
  Crossroads() {
    for (int r = 0; r < g.rows; ++r) {
      for (int c = 0; c < g.cols; ++c) {
        const Eigen::Vector2d p = g.centreOf({r, c});
        // Centred on a cell (0.16 m off the ego corner): an odd width with one ridge cell.
        free.at(r, c) = (std::abs(p.x() - 0.16) <= 4.0 || std::abs(p.y() - 0.16) <= 4.0) ? 1 : 0;
        bev.at(r, c) = {0.2f, free.at(r, c) ? 0.3f : 0.8f, 0.5f};
      }
    }
  }
};

TEST(TrainingLabels, FindsTheFourRoadEndsAsFrontiers) {
  Crossroads x;
  int n = 0;
  (void)frontierClusters(x.free, x.blind, {}, &n);
  EXPECT_EQ(n, 4);
}

TEST(TrainingLabels, SampleHasALongRouteAndAMaskThatSkipsRidgesAndTargets) {
  Crossroads x;
  TrainingLabelParams p;
  p.p_augment = 0.0;
  p.shift_m = 0.0;
  std::mt19937_64 rng(11);
  auto s = makeTrainingSample(x.bev, x.free, x.blind, p, &rng);
  ASSERT_TRUE(s.hasValue()) << s.status().message();
  ASSERT_TRUE(s->has_route);
  EXPECT_GT(s->route.lengthM(), 32.0);
  // The medial ridge of a road (its centre line) has no EDT gradient: unsupervised.
  const auto& g = x.g;
  EXPECT_EQ(s->mask.at(g.cellOf({20.0, 0.16})), 0);
  EXPECT_EQ(s->mask.at(g.cellOf({20.0, 2.0})), 1);
  std::size_t supervised = 0;
  for (auto v : s->mask.values()) supervised += v;
  EXPECT_GT(supervised, g.cellCount() / 2);
  // Every supervised free cell's target points along the road (x or y axis).
  for (double t : {10.0, 20.0}) {
    const float a = s->target_angle.at(g.cellOf({t, 2.0}));
    EXPECT_NEAR(std::abs(std::sin(2 * a)), 0.0, 0.1) << a;
  }
}

// Route-tangent labels: inside free space every reached cell (the road's centre ridge included)
// takes the clean route's direction, the same for the whole straight leg; outside it still points
// back into the road, as the gradient label does.
TEST(TrainingLabels, RouteTangentLabelFollowsTheCleanRouteInsideAndPointsBackOutside) {
  Crossroads x;
  TrainingLabelParams p;
  p.p_augment = 0.0;
  p.shift_m = 0.0;
  p.field = LabelField::kRouteTangent;
  std::mt19937_64 rng(11);
  auto s = makeTrainingSample(x.bev, x.free, x.blind, p, &rng);
  ASSERT_TRUE(s.hasValue()) << s.status().message();
  ASSERT_TRUE(s->has_route);
  const auto& g = x.g;
  // The route's first leg from its start frontier towards the crossing: one direction.
  const Eigen::Vector2d start = s->route.points.front();
  const Eigen::Vector2d towards_centre = -start.normalized();
  // Along the road axis the start lies on (x or y), within a few degrees (the route's first
  // vertex need not be on the axis); the same to within 0.01 rad across the whole leg.
  const Eigen::Vector2d axis = std::abs(start.x()) > std::abs(start.y())
                                   ? Eigen::Vector2d(towards_centre.x() > 0 ? 1 : -1, 0)
                                   : Eigen::Vector2d(0, towards_centre.y() > 0 ? 1 : -1);
  const double expected = std::atan2(axis.y(), axis.x());
  std::vector<double> angles;
  for (double along : {0.6, 0.8}) {
    for (double side : {-3.0, 0.16, 3.0}) {  // across the road, the centre ridge included
      const Eigen::Vector2d on_leg = start * along;
      const Eigen::Vector2d normal(-towards_centre.y(), towards_centre.x());
      const core::CellIndex c = g.cellOf(on_leg + side * normal);
      ASSERT_EQ(x.free.at(c), 1);
      EXPECT_EQ(s->mask.at(c), 1) << along << " " << side;
      EXPECT_NEAR(std::remainder(s->target_angle.at(c) - expected, 2 * M_PI), 0.0, 0.1);
      angles.push_back(s->target_angle.at(c));
    }
  }
  for (double a : angles) EXPECT_NEAR(std::remainder(a - angles[0], 2 * M_PI), 0.0, 0.01);
  // Outside the road (a wall cell beside the first leg) the label points towards the road.
  const Eigen::Vector2d normal(-towards_centre.y(), towards_centre.x());
  const Eigen::Vector2d wall = start * 0.7 + 6.0 * normal;
  const core::CellIndex w = g.cellOf(wall);
  ASSERT_EQ(x.free.at(w), 0);
  const float a = s->target_angle.at(w);
  const Eigen::Vector2d dir(std::cos(a), std::sin(a));
  EXPECT_LT(dir.dot(normal), -0.9);
}

TEST(TrainingLabels, AnUnknownLabelFieldIsNamed) {
  auto p = labelParamsFromYaml(YAML::Load("{field: skeleton}"), "train.yaml");
  ASSERT_FALSE(p);
  EXPECT_NE(p.status().message().find("labels.field = 'skeleton'"), std::string::npos)
      << p.status().message();
  auto ok = labelParamsFromYaml(YAML::Load("{field: route_tangent, route_rdp_m: 0.3}"), "t.yaml");
  ASSERT_TRUE(ok) << ok.status().message();
  EXPECT_EQ(ok->field, LabelField::kRouteTangent);
  EXPECT_FALSE(labelParamsFromYaml(YAML::Load("{route_rdp_m: -1}"), "t.yaml"));
}

// Route shape noise: decimation keeps the ends and vertices about route_decimation_m apart, all
// on the clean route; jitter then moves each vertex off it by about route_jitter_m.
TEST(TrainingLabels, RouteShapeNoiseDecimatesThenJittersTheRouteVertices) {
  Crossroads x;
  TrainingLabelParams p;
  p.p_augment = 0.0;
  p.shift_m = 0.0;
  p.field = LabelField::kRouteTangent;
  std::mt19937_64 clean_rng(5);
  auto clean = makeTrainingSample(x.bev, x.free, x.blind, p, &clean_rng);
  ASSERT_TRUE(clean.hasValue() && clean->has_route);
  p.route_decimation_m = 15.0;
  std::mt19937_64 rng(5);
  auto decimated = makeTrainingSample(x.bev, x.free, x.blind, p, &rng);
  ASSERT_TRUE(decimated.hasValue() && decimated->has_route);
  const auto& a = clean->route.points;
  const auto& b = decimated->route.points;
  ASSERT_GE(b.size(), 3u);
  EXPECT_LT(b.size(), a.size() / 10);
  EXPECT_EQ(b.front(), a.front());
  EXPECT_EQ(b.back(), a.back());
  for (std::size_t i = 1; i + 1 < b.size(); ++i) {
    EXPECT_GE((b[i] - b[i - 1]).norm(), 14.0) << i;
    EXPECT_LE((b[i] - b[i - 1]).norm(), 16.5) << i;
    EXPECT_NE(std::find(a.begin(), a.end(), b[i]), a.end()) << "vertex " << i << " is a route cell";
  }
  // The label does not see the noise: the same target with and without it.
  EXPECT_EQ(decimated->target_angle.values(), clean->target_angle.values());
  p.route_jitter_m = 0.8;
  double sum_sq = 0.0;
  std::size_t n = 0;
  for (int trial = 0; trial < 20; ++trial) {
    std::mt19937_64 r1(100 + trial), r2(100 + trial);
    TrainingLabelParams q = p;
    q.route_jitter_m = 0.0;
    auto plain = makeTrainingSample(x.bev, x.free, x.blind, q, &r1);
    auto jittered = makeTrainingSample(x.bev, x.free, x.blind, p, &r2);
    ASSERT_TRUE(plain.hasValue() && jittered.hasValue());
    if (!plain->has_route || plain->route.size() != jittered->route.size()) continue;
    for (std::size_t i = 0; i < plain->route.size(); ++i) {
      sum_sq += (jittered->route.points[i] - plain->route.points[i]).squaredNorm();
      ++n;
    }
  }
  ASSERT_GT(n, 40u);
  // Two axes of N(0, 0.8): the mean squared displacement is 2 * 0.64.
  EXPECT_NEAR(sum_sq / static_cast<double>(n), 2 * 0.64, 0.4);
  EXPECT_FALSE(labelParamsFromYaml(YAML::Load("{route_jitter_m: -0.1}"), "t.yaml"));
  auto ok = labelParamsFromYaml(YAML::Load("{route_decimation_m: 15, route_jitter_m: 0.8}"), "t");
  ASSERT_TRUE(ok) << ok.status().message();
  EXPECT_EQ(ok->route_decimation_m, 15.0);
  EXPECT_EQ(ok->route_jitter_m, 0.8);
}

TEST(TrainingLabels, AugmentationWarpsInverselyWithoutHoles) {
  Crossroads x;
  TrainingLabelParams p;
  p.p_augment = 1.0;
  p.p_rotate = 1.0;
  p.p_dropout = 0.0;
  std::mt19937_64 rng(3);
  auto s = makeTrainingSample(x.bev, x.free, x.blind, p, &rng);
  ASSERT_TRUE(s.hasValue());
  // Inverse warping leaves no empty cells inside the circle the rotation keeps in view.
  const auto& g = x.g;
  int holes = 0;
  for (int r = 0; r < g.rows; ++r) {
    for (int c = 0; c < g.cols; ++c) {
      if (g.centreOf({r, c}).norm() < 30.0 && s->bev.at(r, c)[2] == 0.f) ++holes;
    }
  }
  EXPECT_EQ(holes, 0);
}

TEST(DatasetFormat, WritesAndReadsASampleBack) {
  Crossroads x;
  std::mt19937_64 rng(5);
  auto s = makeTrainingSample(x.bev, x.free, x.blind, {}, &rng);
  ASSERT_TRUE(s.hasValue());
  const SampleTensors t = toTensors(*s);
  const auto dir = std::filesystem::temp_directory_path() / "orfield_dataset_format_test";
  std::filesystem::create_directories(dir);
  ASSERT_TRUE(writeSample(dir, "sample_000000", t).isOk());
  auto back = readSample(dir / "sample_000000.json");
  ASSERT_TRUE(back.hasValue()) << back.status().message();
  EXPECT_EQ(back->rows, 200);
  EXPECT_EQ(back->input, t.input);
  EXPECT_EQ(back->target_angle, t.target_angle);
  EXPECT_EQ(back->mask, t.mask);
  // A truncated data file is an error naming it.
  std::filesystem::resize_file(dir / "sample_000000.bin", 100);
  auto bad = readSample(dir / "sample_000000.json");
  ASSERT_FALSE(bad.hasValue());
  EXPECT_NE(bad.status().message().find("sample_000000.bin"), std::string::npos);
  std::filesystem::remove_all(dir);
}

// Found by fuzz/fuzz_sample_header (fuzz/corpus/sample_header/crash_header_is_a_string): a header
// that is JSON but not an object, or whose fields are not strings, is an error naming the file,
// not an uncaught nlohmann::json::type_error.
TEST(DatasetFormat, AHeaderThatIsNotAnObjectOrHasNonStringFieldsIsAnError) {
  const auto dir = std::filesystem::temp_directory_path() / "orfield_dataset_format_bad_header";
  std::filesystem::create_directories(dir);
  const auto file = dir / "sample.json";
  for (const char* text :
       {"\"offset\": 0", "[1, 2]", "{\"format\": 1, \"dtype\": \"float32\"}",
        "{\"format\": \"orfield-sample-v1\", \"dtype\": \"float32\", \"data\": 7, "
        "\"tensors\": [{\"shape\": [6, 2, 2]}]}"}) {
    std::ofstream(file) << text;
    const auto r = readSample(file);
    ASSERT_FALSE(r.hasValue()) << text;
    EXPECT_NE(r.status().message().find("sample.json"), std::string::npos) << r.status().message();
  }
  std::filesystem::remove_all(dir);
}

// A shape of 4e30 or 2.5 was converted to int by get<int>() (undefined behaviour): it is an
// error naming the shape entry.
TEST(DatasetFormat, AShapeThatIsNotASmallPositiveIntegerIsAnErrorNamingIt) {
  const auto dir = std::filesystem::temp_directory_path() / "orfield_dataset_format_bad_shape";
  std::filesystem::create_directories(dir);
  const auto file = dir / "sample.json";
  for (const char* rows : {"4e30", "2.5", "-3", "99999999999999999999"}) {
    std::ofstream(file) << "{\"format\": \"orfield-sample-v1\", \"dtype\": \"float32\", \"data\": "
                           "\"sample.bin\", \"tensors\": [{\"shape\": [6, "
                        << rows << ", 2]}]}";
    const auto r = readSample(file);
    ASSERT_FALSE(r.hasValue()) << rows;
    EXPECT_NE(r.status().message().find("shape[1]"), std::string::npos) << r.status().message();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
