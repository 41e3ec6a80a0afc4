// TrainConfig and the training run: the shipped configs load, never train on a town an ablation
// config evaluates on, bad files are named errors, and a stopped run resumes without losing or
// repeating an iteration.
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <set>

#include "learn_test_support.hpp"
#include "orfield/learn/trainer.hpp"

namespace orfield::learn {
namespace {

const std::filesystem::path kSource = ORFIELD_SOURCE_DIR;

std::vector<std::filesystem::path> filesIn(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() == ".yaml") out.push_back(e.path());
  }
  return out;
}

// "<sim config stem>_s<seed>" of every sim-driven ablation config (the driver's seed, else the
// sim config's).
std::set<std::string> evaluatedTowns() {
  std::set<std::string> towns;
  for (const auto& f : filesIn(kSource / "configs/ablation")) {
    const YAML::Node root = YAML::LoadFile(f.string());
    const YAML::Node d = root["driver"];
    if (!d || d["plugin"].as<std::string>() != "sim") continue;
    const std::filesystem::path sim = f.parent_path() / d["config"].as<std::string>();
    long long seed = d["seed"] ? d["seed"].as<long long>() : -1;
    if (seed < 0) seed = YAML::LoadFile(sim.string())["seed"].as<long long>();
    towns.insert(sim.stem().string() + "_s" + std::to_string(seed));
  }
  return towns;
}

TEST(TrainConfig, ShippedConfigsLoad) {
  const auto files = filesIn(kSource / "configs/train");
  ASSERT_FALSE(files.empty());
  for (const auto& f : files) {
    auto c = TrainConfig::fromFile(f);
    EXPECT_TRUE(c) << f << ": " << c.status().toString();
  }
}

TEST(TrainConfig, NoTrainingOrValidationTownIsAnAblationTown) {
  const std::set<std::string> evaluated = evaluatedTowns();
  ASSERT_FALSE(evaluated.empty());
  for (const auto& f : filesIn(kSource / "configs/train")) {
    auto c = TrainConfig::fromFile(f);
    ASSERT_TRUE(c) << c.status().toString();
    std::vector<TownSpec> towns = c->data.towns;
    towns.push_back(c->validation);
    for (const TownSpec& t : towns) {
      const std::string town = t.config.stem().string() + "_s" + std::to_string(t.seed);
      EXPECT_EQ(evaluated.count(town), 0u)
          << f << " trains on " << town << ", which an ablation config evaluates on";
    }
  }
}

// "<sim config stem>_s<seed>" of every town a training config trains or validates on.
std::set<std::string> trainedTowns() {
  std::set<std::string> towns;
  for (const auto& f : filesIn(kSource / "configs/train")) {
    auto c = TrainConfig::fromFile(f);
    if (!c) continue;  // ShippedConfigsLoad reports it
    std::vector<TownSpec> all = c->data.towns;
    all.push_back(c->validation);
    for (const TownSpec& t : all)
      towns.insert(t.config.stem().string() + "_s" + std::to_string(t.seed));
  }
  return towns;
}

// configs/validation/ selects models: its towns are neither trained on nor evaluated on.
TEST(TrainConfig, ModelSelectionTownsAreNeitherTrainingTownsNorEvaluationTowns) {
  const std::set<std::string> evaluated = evaluatedTowns();
  std::set<std::string> trained = trainedTowns();
  // The training configs' own validation town may also be a model-selection town.
  for (const auto& f : filesIn(kSource / "configs/train")) {
    if (auto c = TrainConfig::fromFile(f)) {
      trained.erase(c->validation.config.stem().string() + "_s" +
                    std::to_string(c->validation.seed));
    }
  }
  const auto files = filesIn(kSource / "configs/validation");
  ASSERT_FALSE(files.empty());
  for (const auto& f : files) {
    const YAML::Node d = YAML::LoadFile(f.string())["driver"];
    ASSERT_TRUE(d && d["plugin"].as<std::string>() == "sim") << f;
    const std::filesystem::path sim = f.parent_path() / d["config"].as<std::string>();
    const std::string town = sim.stem().string() + "_s" + std::to_string(d["seed"].as<long long>());
    EXPECT_EQ(evaluated.count(town), 0u) << f << " selects on " << town << ", an evaluation town";
    EXPECT_EQ(trained.count(town), 0u) << f << " selects on " << town << ", a training town";
  }
}

class TrainConfigFile : public ::testing::Test {
 protected:
  std::filesystem::path write(const std::string& text) {
    const auto p = dir_.path / "train.yaml";
    std::ofstream(p) << text;
    return p;
  }
  std::string town() const {
    return "{config: " + (kSource / "configs/sim/european.yaml").string() + ", seed: 901}";
  }
  test::TempDir dir_{"orfield_train_config"};
};

TEST_F(TrainConfigFile, UnknownKeyIsNamedWithTheFile) {
  auto c = TrainConfig::fromFile(write("data: {towns: [" + town() + "], validation: " + town() +
                                       "}\noptimiser: {iteratons: 5}\n"));
  ASSERT_FALSE(c);
  EXPECT_NE(c.status().message().find("optimiser.iteratons"), std::string::npos);
  EXPECT_NE(c.status().message().find("train.yaml"), std::string::npos);
}

TEST_F(TrainConfigFile, ValidationTownMustNotBeATrainingTown) {
  auto c =
      TrainConfig::fromFile(write("data: {towns: [" + town() + "], validation: " + town() + "}\n"));
  ASSERT_FALSE(c);
  EXPECT_NE(c.status().message().find("also a training town"), std::string::npos);
}

TEST_F(TrainConfigFile, MissingSimConfigIsNamed) {
  auto c = TrainConfig::fromFile(
      write("data: {towns: [{config: nowhere.yaml}], validation: " + town() + "}\n"));
  ASSERT_FALSE(c);
  EXPECT_NE(c.status().message().find("nowhere.yaml"), std::string::npos);
}

TEST_F(TrainConfigFile, AMissingWarmStartModelIsNamed) {
  const std::string data = "data: {towns: [" + town() + "], validation: {config: " +
                           (kSource / "configs/sim/suburban.yaml").string() + ", seed: 902}}\n";
  auto c = TrainConfig::fromFile(write(data + "optimiser: {init_from: gone/model.pt}\n"));
  ASSERT_FALSE(c);
  EXPECT_NE(c.status().message().find("optimiser.init_from"), std::string::npos);
  EXPECT_NE(c.status().message().find("gone/model.pt"), std::string::npos);
}

TEST_F(TrainConfigFile, AbsurdValuesAreRefused) {
  const std::string data = "data: {towns: [" + town() + "], validation: {config: " +
                           (kSource / "configs/sim/suburban.yaml").string() + ", seed: 902}}\n";
  for (const std::string bad : {"optimiser: {lr: -1}", "optimiser: {batch_size: 0}",
                                "run: {threads: 0}", "network: {downsample: 7}"}) {
    auto c = TrainConfig::fromFile(write(data + bad + "\n"));
    EXPECT_FALSE(c) << bad;
  }
}

TEST_F(TrainConfigFile, TheEgoLossWeightIsReadAndABadOneIsNamed) {
  const std::string data = "data: {towns: [" + town() + "], validation: {config: " +
                           (kSource / "configs/sim/suburban.yaml").string() + ", seed: 902}}\n";
  auto c = TrainConfig::fromFile(write(data + "optimiser: {ego_weight: 4, ego_radius_m: 20}\n"));
  ASSERT_TRUE(c) << c.status().message();
  EXPECT_EQ(c->ego_weight, 4.0);
  EXPECT_EQ(c->ego_radius_m, 20.0);
  auto bad = TrainConfig::fromFile(write(data + "optimiser: {ego_weight: 0.5}\n"));
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.status().message().find("optimiser.ego_weight"), std::string::npos)
      << bad.status().message();
}

TEST(EgoLossWeights, CellsWithinTheRadiusOfTheEgoWeighMore) {
  const auto g = orfield::core::GridGeometry::centred(0.16, 400, 400);
  const std::vector<float> w = egoLossWeights(g, 4.0, 20.0);
  ASSERT_EQ(w.size(), g.cellCount());
  EXPECT_EQ(w[g.linearIndex(g.cellOf({0.1, 0.1}))], 4.f);
  EXPECT_EQ(w[g.linearIndex(g.cellOf({19.0, -5.0}))], 4.f);
  EXPECT_EQ(w[g.linearIndex(g.cellOf({21.0, 0.0}))], 1.f);
  EXPECT_EQ(w[g.linearIndex(g.cellOf({-30.0, 30.0}))], 1.f);
  std::size_t heavy = 0;
  for (float v : w) heavy += v == 4.f;
  // The disc of 20 m radius in cells of 0.16 m: pi 125^2, within a few per cent.
  EXPECT_NEAR(static_cast<double>(heavy), M_PI * 125.0 * 125.0, 0.02 * M_PI * 125.0 * 125.0);
  for (float v : egoLossWeights(g, 4.0, 0.0)) ASSERT_EQ(v, 1.f);
}

// A short real run on two 12-frame towns: stop after the first checkpoint, resume, finish.
TEST_F(TrainConfigFile, StoppedRunResumesWithoutLosingOrRepeatingIterations) {
  const std::string sim = (kSource / "configs/sim/european.yaml").string();
  auto c = TrainConfig::fromFile(
      write("name: tiny\nnetwork: {base_channels: 4, downsample: 8, depth: 1, context_blocks: 1}\n"
            "data: {towns: [{config: " +
            sim + ", seed: 903, frames: 12}], validation: {config: " + sim +
            ", seed: 904, frames: 12}, validation_samples: 2, pool_frames: 2, full_scans: 2}\n"
            "optimiser: {iterations: 6, batch_size: 2}\n"
            "run: {log_every: 1, validate_every: 3, checkpoint_every: 3}\n"));
  ASSERT_TRUE(c) << c.status().toString();
  const auto out = dir_.path / "run";
  std::atomic<bool> stop{false};
  auto first = train(
      *c, out, false, "test",
      [&](const TrainProgress& p) {
        if (p.iteration >= 3) stop = true;
      },
      &stop);
  ASSERT_TRUE(first) << first.status().toString();
  EXPECT_FALSE(first->finished);
  EXPECT_EQ(first->iteration, 3);
  EXPECT_FALSE(train(*c, out, false, "test", {}, nullptr)) << "a second fresh run must refuse";
  auto second = train(*c, out, true, "test", {}, nullptr);
  ASSERT_TRUE(second) << second.status().toString();
  EXPECT_TRUE(second->finished);
  EXPECT_EQ(second->card.training.iterations, 6);
  EXPECT_EQ(second->card.training.samples, 12);
  std::ifstream log(out / "train.jsonl");
  std::vector<long> its;
  for (std::string line; std::getline(log, line);) {
    its.push_back(YAML::Load(line)["iteration"].as<long>());
  }
  EXPECT_EQ(its, (std::vector<long>{1, 2, 3, 4, 5, 6}));
  EXPECT_TRUE(std::filesystem::exists(out / "model.pt"));
  EXPECT_TRUE(std::filesystem::exists(out / "model.json"));
  EXPECT_TRUE(std::filesystem::exists(out / "loss.png"));
  EXPECT_TRUE(std::filesystem::exists(out / "config.yaml"));
}

// The end-to-end baseline through the same loop, keeping the best validation weights: a short
// real run on 12-frame towns; model.pt is best.pt and the card names its iteration.
TEST_F(TrainConfigFile, TrajectoryRunKeepsTheWeightsOfTheLowestValidationLoss) {
  const std::string sim = (kSource / "configs/sim/european.yaml").string();
  auto c = TrainConfig::fromFile(
      write("name: tiny_e2e\nnetwork: {architecture: trajectory_cnn, base_channels: 4, depth: 2, "
            "waypoints: 4, waypoint_spacing_m: 1.0}\n"
            "observation: {resolution_m: 0.64, rows: 96, cols: 96}\n"
            "data: {towns: [{config: " +
            sim + ", seed: 903, frames: 12}], validation: {config: " + sim +
            ", seed: 904, frames: 12}, validation_samples: 2, pool_frames: 2}\n"
            "trajectory: {min_future_m: 2.0}\n"
            "optimiser: {iterations: 6, batch_size: 2, lr: 0.01}\n"
            "run: {log_every: 1, validate_every: 1, checkpoint_every: 3, keep_best: true}\n"));
  ASSERT_TRUE(c) << c.status().toString();
  const auto out = dir_.path / "e2e";
  auto run = train(*c, out, false, "test", {}, nullptr);
  ASSERT_TRUE(run) << run.status().toString();
  ASSERT_TRUE(run->finished);
  std::ifstream log(out / "train.jsonl");
  long best_it = 0;
  double best = 1e300;
  for (std::string line; std::getline(log, line);) {
    const YAML::Node r = YAML::Load(line);
    if (r["val_loss"].as<double>() < best) {
      best = r["val_loss"].as<double>();
      best_it = r["iteration"].as<long>();
    }
  }
  EXPECT_EQ(run->card.training.selected_iteration, best_it);
  EXPECT_NEAR(run->card.training.final_val_loss, best, 1e-9);
  EXPECT_GT(run->card.training.identity_val_loss, 0.0) << "the route-following loss is measured";
  auto card = ModelCard::read(out / "model.json");
  ASSERT_TRUE(card) << card.status().toString();
  EXPECT_TRUE(card->network.predictsTrajectory());
  EXPECT_EQ(card->training.selected_iteration, best_it);
  auto bytes = [](const std::filesystem::path& f) {
    std::ifstream in(f, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_EQ(bytes(out / "model.pt"), bytes(out / "best.pt")) << "model.pt is the best weights";
}

}  // namespace
}  // namespace orfield::learn
