// The shipped model (models/deeporfield.pt, found as the `deep` plugin finds it): it loads, its
// card fits the paper's grid, and it gives the stored reference output for a fixed synthetic
// input (shipped_model_reference.json, tolerance 1e-4 half-turns = 0.018 deg). After retraining,
// regenerate the reference with ORFIELD_WRITE_SHIPPED_REFERENCE=1 (the test then fails on
// purpose, so a run that rewrites the reference never passes).
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <fstream>

#include "learn_test_support.hpp"
#include "orfield/io/atomic_file.hpp"
#include "orfield/learn/field_model.hpp"
#include "orfield/learn/shipped_model.hpp"
#include "orfield/learn/trajectory_model.hpp"

namespace orfield::learn {
namespace {

const std::filesystem::path kReference =
    std::filesystem::path(ORFIELD_SOURCE_DIR) / "tests/unit/learn/shipped_model_reference.json";
constexpr double kTolerance = 1e-4;

TEST(ShippedModel, LoadsFromTheBuildTreeWithAPaperGridCard) {
  auto path = shippedModelPath();
  ASSERT_TRUE(path) << path.status().toString();
  auto m = FieldModel::load(*path);
  ASSERT_TRUE(m) << m.status().toString();
  EXPECT_TRUE(m->card().checkGrid(core::GridGeometry::centred(0.16, 400, 400)).isOk());
  EXPECT_GT(m->card().training.iterations, 0);
  EXPECT_FALSE(m->card().training.towns.empty());
}

TEST(ShippedModel, GivesTheStoredReferenceOutput) {
  auto path = shippedModelPath();
  ASSERT_TRUE(path) << path.status().toString();
  auto m = FieldModel::load(*path);
  ASSERT_TRUE(m) << m.status().toString();
  const core::GridGeometry g =
      core::GridGeometry::centred(m->card().resolution_m, m->card().rows, m->card().cols);
  auto in = m->inputOf(test::roadObservation(g));
  ASSERT_TRUE(in) << in.status().toString();
  auto delta = m->predictOffset(*in, 2);
  ASSERT_TRUE(delta) << delta.status().toString();
  std::vector<std::pair<int, int>> cells;
  for (int r = 0; r < g.rows; r += g.rows / 8) {
    for (int c = 0; c < g.cols; c += g.cols / 8) cells.emplace_back(r, c);
  }
  if (std::getenv("ORFIELD_WRITE_SHIPPED_REFERENCE")) {
    nlohmann::json j{{"tolerance_half_turns", kTolerance}, {"cells", nlohmann::json::array()}};
    for (auto [r, c] : cells) {
      j["cells"].push_back({r, c, (*delta)[static_cast<std::size_t>(r * g.cols + c)]});
    }
    ASSERT_TRUE(io::writeFileAtomic(kReference, j.dump(1) + "\n").isOk());
    FAIL() << "wrote " << kReference << "; run again without ORFIELD_WRITE_SHIPPED_REFERENCE";
  }
  std::ifstream file(kReference);
  ASSERT_TRUE(file) << kReference << " is missing";
  const nlohmann::json ref = nlohmann::json::parse(file);
  ASSERT_EQ(ref["cells"].size(), cells.size());
  for (const auto& cell : ref["cells"]) {
    const int r = cell[0].get<int>(), c = cell[1].get<int>();
    EXPECT_NEAR((*delta)[static_cast<std::size_t>(r * g.cols + c)], cell[2].get<double>(),
                kTolerance)
        << "cell (" << r << ", " << c << ")";
  }
}

}  // namespace
}  // namespace orfield::learn

// The shipped end-to-end baseline (models/end_to_end.pt, found as the `end_to_end` planner finds
// it): it loads as a trajectory_cnn on the paper's grid and gives the stored reference waypoints
// for the same synthetic road (shipped_end_to_end_reference.json, tolerance 1e-3 m); regenerate
// as above after retraining.
namespace orfield::learn {
namespace {

const std::filesystem::path kEndToEndReference =
    std::filesystem::path(ORFIELD_SOURCE_DIR) /
    "tests/unit/learn/shipped_end_to_end_reference.json";

TEST(ShippedEndToEndModel, LoadsAndGivesTheStoredReferenceWaypoints) {
  auto path = shippedModelPath(kShippedTrajectoryModelName);
  ASSERT_TRUE(path) << path.status().toString();
  auto m = TrajectoryModel::load(*path);
  ASSERT_TRUE(m) << m.status().toString();
  EXPECT_TRUE(m->card().checkGrid(core::GridGeometry::centred(0.16, 400, 400)).isOk());
  EXPECT_GT(m->card().training.iterations, 0);
  EXPECT_LT(m->card().training.final_val_loss, m->card().training.identity_val_loss)
      << "the shipped model beats following the OSM route on its validation set";
  core::Observation obs =
      test::roadObservation(core::GridGeometry::centred(0.16, m->card().rows, m->card().cols));
  obs.route_window.points = {{-20, 0}, {30, 0}};
  auto path_out = m->predictPath(obs, 1);
  ASSERT_TRUE(path_out) << path_out.status().toString();
  if (std::getenv("ORFIELD_WRITE_SHIPPED_REFERENCE")) {
    nlohmann::json j{{"tolerance_m", 1e-3}, {"waypoints", nlohmann::json::array()}};
    for (const auto& p : path_out->points) j["waypoints"].push_back({p.x(), p.y()});
    ASSERT_TRUE(io::writeFileAtomic(kEndToEndReference, j.dump(1) + "\n").isOk());
    FAIL() << "wrote " << kEndToEndReference
           << "; run again without ORFIELD_WRITE_SHIPPED_REFERENCE";
  }
  std::ifstream file(kEndToEndReference);
  ASSERT_TRUE(file) << kEndToEndReference << " is missing";
  const nlohmann::json ref = nlohmann::json::parse(file);
  ASSERT_EQ(ref["waypoints"].size(), path_out->size());
  for (std::size_t i = 0; i < path_out->size(); ++i) {
    EXPECT_NEAR(path_out->points[i].x(), ref["waypoints"][i][0].get<double>(), 1e-3) << i;
    EXPECT_NEAR(path_out->points[i].y(), ref["waypoints"][i][1].get<double>(), 1e-3) << i;
  }
  EXPECT_GT(path_out->points.back().x(), 15.0) << "a straight road: it drives ahead";
  EXPECT_LT(std::abs(path_out->points.back().y()), 3.0) << "and stays on the road";
}

}  // namespace
}  // namespace orfield::learn
