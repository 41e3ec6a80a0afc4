// The end-to-end baseline (En.) pieces of orfield::learn: the trajectory_cnn spec and its card,
// waypoints along a path, the network's shapes through TrajectoryModel, a tiny network fitting
// one trajectory, the recipe on a recorded simulated sequence (waypoints ahead, the mirror) and
// bad input.
#include <nlohmann/json.hpp>

#include <fstream>

#include "learn_test_support.hpp"
#include "orfield/learn/field_model.hpp"
#include "orfield/learn/sample_recipe.hpp"
#include "orfield/learn/trainer.hpp"
#include "orfield/learn/trajectory_model.hpp"
#include "orfield/sim/recorder.hpp"
#include "orfield/sim/sim_config.hpp"

namespace orfield::learn {
namespace {

// A tiny trajectory network for 32 x 32 grids: 8 channels, downsample 2, depth 2, 6 waypoints.
NetworkSpec tinyTrajectorySpec() {
  NetworkSpec s = NetworkSpec::trajectory();
  s.base_channels = 8;
  s.downsample = 2;
  s.depth = 2;
  s.dropout = 0.0;
  s.waypoints = 6;
  s.waypoint_spacing_m = 2.0;
  return s;
}

// The road scene of learn_test_support with a left curve as the driven future.
observe::SampleTensors curveSample(const core::GridGeometry& g, const NetworkSpec& spec) {
  observe::SampleTensors s = test::turnSample(g, 0.0);
  core::Path curve;
  for (int i = 0; i <= 40; ++i) {
    const double a = i * 0.05;  // a 10 m radius left turn
    curve.points.emplace_back(10.0 * std::sin(a), 10.0 * (1.0 - std::cos(a)));
  }
  waypointsAlong(curve, spec.waypoints, spec.waypoint_spacing_m, &s.waypoints, &s.waypoint_valid);
  s.route_waypoints.assign(s.waypoints.size(), 0.f);
  return s;
}

TEST(TrajectorySpec, ValidatesAndRoundTripsThroughTheCard) {
  NetworkSpec s = NetworkSpec::trajectory();
  ASSERT_TRUE(s.validate().isOk());
  EXPECT_TRUE(s.predictsTrajectory());
  EXPECT_EQ(s.sideMultiple(), 8) << "the encoder pools what is left: only the unshuffle counts";
  s.waypoints = 1;
  EXPECT_NE(s.validate().message().find("waypoints"), std::string::npos);
  auto parsed = NetworkSpec::fromYaml(YAML::Load("{architecture: trajectory_cnn, waypoints: 8}"));
  ASSERT_TRUE(parsed) << parsed.status().toString();
  EXPECT_EQ(parsed->waypoints, 8);
  EXPECT_DOUBLE_EQ(parsed->waypoint_spacing_m, 1.25);
  EXPECT_EQ(parsed->depth, 3) << "trajectory_cnn defaults";
}

TEST(WaypointsAlong, PlacesPointsByArcLengthAndMarksThoseBeyondTheEnd) {
  core::Path l;  // 3 m ahead, then 2 m to the left
  l.points = {{0, 0}, {3, 0}, {3, 2}};
  std::vector<float> xy, valid;
  waypointsAlong(l, 4, 1.5, &xy, &valid);
  ASSERT_EQ(xy.size(), 8u);
  EXPECT_FLOAT_EQ(xy[0], 1.5f);  // s = 1.5
  EXPECT_FLOAT_EQ(xy[1], 0.f);
  EXPECT_FLOAT_EQ(xy[2], 3.f);  // s = 3.0: the corner
  EXPECT_NEAR(xy[3], 0.f, 1e-6);
  EXPECT_FLOAT_EQ(xy[4], 3.f);  // s = 4.5: 1.5 m up the second leg
  EXPECT_FLOAT_EQ(xy[5], 1.5f);
  EXPECT_EQ(valid, (std::vector<float>{1, 1, 1, 0})) << "s = 6 is past the 5 m path";
  EXPECT_FLOAT_EQ(xy[6], 3.f);
  EXPECT_FLOAT_EQ(xy[7], 2.f) << "beyond the end: the last point";
}

TEST(TrajectoryModel, PredictsKWaypointsFromTheEgoAndRefusesFieldCards) {
  test::TempDir dir("trajectory_model");
  const auto g = test::tinyGrid();
  const NetworkSpec spec = tinyTrajectorySpec();
  ASSERT_TRUE(writeUntrainedModel(spec, g, dir.path / "e2e.pt", 1).isOk());
  auto model = TrajectoryModel::load(dir.path / "e2e.pt");
  ASSERT_TRUE(model) << model.status().toString();
  core::Observation obs = test::roadObservation(g);
  obs.route_window.points = {{0, 0}, {10, 0}};
  auto path = model->predictPath(obs, 1);
  ASSERT_TRUE(path) << path.status().toString();
  ASSERT_EQ(path->size(), 7u) << "the ego, then 6 waypoints";
  EXPECT_EQ(path->points.front(), Eigen::Vector2d::Zero());
  for (const auto& p : path->points) EXPECT_TRUE(p.allFinite());

  auto as_field = FieldModel::load(dir.path / "e2e.pt");
  ASSERT_FALSE(as_field);
  EXPECT_NE(as_field.status().message().find("end_to_end planner"), std::string::npos);
  ASSERT_TRUE(writeUntrainedModel(test::tinySpec(), g, dir.path / "field.pt", 1).isOk());
  auto wrong = TrajectoryModel::load(dir.path / "field.pt");
  ASSERT_FALSE(wrong);
  EXPECT_NE(wrong.status().message().find("deep field source"), std::string::npos);
}

TEST(TrajectoryModel, BadInputIsAStatusNamingIt) {
  test::TempDir dir("trajectory_bad");
  const auto g = test::tinyGrid();
  ASSERT_TRUE(writeUntrainedModel(tinyTrajectorySpec(), g, dir.path / "e2e.pt", 1).isOk());
  auto model = TrajectoryModel::load(dir.path / "e2e.pt");
  ASSERT_TRUE(model);
  core::Observation nan_bev = test::roadObservation(g);
  nan_bev.bev.at(3, 4)[1] = std::nanf("");
  auto a = model->predictPath(nan_bev, 1);
  ASSERT_FALSE(a);
  EXPECT_NE(a.status().message().find("non-finite BEV height at cell (3, 4)"), std::string::npos)
      << a.status().message();
  core::Observation no_route = test::roadObservation(g);
  no_route.distance_map.reset();
  auto b = model->predictPath(no_route, 1);
  ASSERT_FALSE(b);
  EXPECT_NE(b.status().message().find("distance map"), std::string::npos);
  auto c = model->predictPath(test::roadObservation(core::GridGeometry::centred(0.5, 16, 16)), 1);
  ASSERT_FALSE(c) << "another grid than the card's";
  auto d = model->predictWaypoints(std::vector<float>(7, 0.f), 1);
  ASSERT_FALSE(d);
  EXPECT_NE(d.status().message().find("expects"), std::string::npos);
}

TEST(TrajectoryOverfit, TinyNetworkFitsOneCurvedTrajectory) {
  const NetworkSpec spec = tinyTrajectorySpec();
  const std::vector<observe::SampleTensors> batch = {curveSample(test::tinyGrid(), spec)};
  const std::vector<double> losses = overfit(spec, batch, 150, 3e-3, 0);
  ASSERT_EQ(losses.size(), 150u);
  EXPECT_GT(losses.front(), 0.5) << "an untrained net drives straight: metres off the curve";
  EXPECT_LT(losses.back(), 0.1 * losses.front())
      << "first " << losses.front() << " m, last " << losses.back() << " m";
}

// One short recorded sequence for the recipe tests (a few seconds to simulate).
std::filesystem::path recordedSequence(const std::filesystem::path& out) {
  auto cfg = sim::loadSimConfig(std::filesystem::path(ORFIELD_SOURCE_DIR) /
                                "configs/sim/drive_small.yaml");
  EXPECT_TRUE(cfg) << cfg.status().toString();
  cfg->frames = 12;
  auto summary = sim::recordSequence(*cfg, out);
  EXPECT_TRUE(summary) << summary.status().toString();
  return summary ? summary->sequence_dir : std::filesystem::path();
}

TEST(TrajectoryRecipe, DrawsTheDrivenFutureAheadAndMirrorsEverythingTogether) {
  test::TempDir dir("trajectory_recipe");
  auto seq = io::KittiSequence::open(recordedSequence(dir.path));
  ASSERT_TRUE(seq) << seq.status().toString();
  observe::ObserverParams obs;
  obs.bev.geometry = core::GridGeometry::centred(0.32, 64, 64);
  TrajectorySampleParams p;
  p.waypoints = 4;
  p.spacing_m = 0.5;
  p.min_future_m = 1.0;
  p.mirror_probability = 0.0;
  const auto plain = trajectoryRecipe(obs, p);
  p.mirror_probability = 1.0;
  const auto mirrored = trajectoryRecipe(obs, p);
  auto frame = plain->load(*seq, 0);
  ASSERT_TRUE(frame) << frame.status().toString();
  std::mt19937_64 rng_a(7), rng_b(7);
  auto a = plain->draw(**frame, &rng_a);
  auto b = mirrored->draw(**frame, &rng_b);
  ASSERT_TRUE(a && b);
  ASSERT_TRUE(a->has_value() && b->has_value()) << "the first frame has a route and a future";
  const observe::SampleTensors &s = **a, &m = **b;
  EXPECT_GT(s.waypoints[0], 0.3f) << "the first waypoint lies ahead (x forward)";
  EXPECT_EQ(s.waypoint_valid[0], 1.f);
  const std::size_t n = 64 * 64;
  for (std::size_t k = 0; k < s.waypoints.size(); k += 2) {
    EXPECT_FLOAT_EQ(m.waypoints[k], s.waypoints[k]);
    EXPECT_FLOAT_EQ(m.waypoints[k + 1], -s.waypoints[k + 1]);
    EXPECT_FLOAT_EQ(m.route_waypoints[k + 1], -s.route_waypoints[k + 1]);
  }
  for (std::size_t r = 0; r < 64; r += 9) {
    for (std::size_t c = 0; c < 64; c += 7) {
      EXPECT_FLOAT_EQ(m.input[r * 64 + c], s.input[r * 64 + (63 - c)]) << "BEV columns reversed";
      EXPECT_FLOAT_EQ(m.input[4 * n + r * 64 + c], -s.input[4 * n + r * 64 + (63 - c)])
          << "the initial field's y negated";
    }
  }
}

}  // namespace
}  // namespace orfield::learn
