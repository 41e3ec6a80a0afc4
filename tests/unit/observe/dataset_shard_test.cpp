// Training data in shards: the shards of `dataset build --shard I/N`, merged, are the whole
// build (index.json and every sample file byte for byte); a sample named in two folders, a
// folder of another grid and a bad shard are refused naming them.
#include "orfield/observe/dataset_shard.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

#include "orfield/sim/recorder.hpp"

namespace orfield::observe {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class DatasetShardTest : public ::testing::Test {
 protected:
  DatasetShardTest() {
    root_ = fs::path(::testing::TempDir()) /
            ("orfield_dataset_shard_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    sim::SimConfig cfg;
    cfg.town.size_m = 160.0;
    cfg.town.block_m = 60.0;
    cfg.frames = 5;
    cfg.seed = 3;
    auto rec = sim::recordSequence(cfg, root_ / "data");
    EXPECT_TRUE(rec.hasValue()) << rec.status().toString();
    config_.sequence = root_ / "data" / "sequences" / "00";
    config_.samples_per_frame = 2;
    config_.seed = 9;
    config_.observation.bev.geometry = core::GridGeometry::centred(0.32, 100, 100);
  }
  ~DatasetShardTest() override { fs::remove_all(root_); }

  fs::path root_;
  DatasetConfig config_;
};

TEST_F(DatasetShardTest, MergedShardsAreTheWholeBuild) {
  auto whole = buildDataset(config_, root_ / "whole");
  ASSERT_TRUE(whole.hasValue()) << whole.status().message();
  ASSERT_EQ(whole->samples, 10u);
  std::vector<fs::path> shards;
  for (int k = 0; k < 3; ++k) {
    shards.push_back(root_ / ("shard" + std::to_string(k)));
    auto s = buildDatasetShard(config_, shards.back(), DatasetShard{k, 3});
    ASSERT_TRUE(s.hasValue()) << s.status().message();
    EXPECT_EQ(s->samples, k < 2 ? 4u : 2u);  // frames 0,3 / 1,4 / 2
  }
  auto merged = mergeDatasets(shards, root_ / "merged");
  ASSERT_TRUE(merged.hasValue()) << merged.status().message();
  EXPECT_EQ(merged->samples, 10u);
  EXPECT_EQ(merged->with_route, whole->with_route);
  EXPECT_EQ(slurp(root_ / "merged" / "index.json"), slurp(root_ / "whole" / "index.json"));
  int files = 0;
  for (const auto& entry : fs::directory_iterator(root_ / "whole")) {
    const std::string name = entry.path().filename().string();
    if (name == "index.json") continue;
    ++files;
    EXPECT_EQ(slurp(root_ / "merged" / name), slurp(entry.path())) << name;
  }
  EXPECT_EQ(files, 20);  // .bin and .json per sample
}

TEST_F(DatasetShardTest, ASampleInTwoFoldersAnotherGridAndABadShardAreRefused) {
  ASSERT_TRUE(buildDatasetShard(config_, root_ / "a", DatasetShard{0, 2}).hasValue());
  auto twice = mergeDatasets({root_ / "a", root_ / "a"}, root_ / "m1");
  ASSERT_FALSE(twice.hasValue());
  EXPECT_NE(twice.status().message().find("sample_000000"), std::string::npos);
  EXPECT_NE(twice.status().message().find("is in two folders"), std::string::npos);
  DatasetConfig other = config_;
  other.observation.bev.geometry = core::GridGeometry::centred(0.32, 80, 80);
  ASSERT_TRUE(buildDatasetShard(other, root_ / "b", DatasetShard{1, 2}).hasValue());
  auto grid = mergeDatasets({root_ / "a", root_ / "b"}, root_ / "m2");
  ASSERT_FALSE(grid.hasValue());
  EXPECT_NE(grid.status().message().find((root_ / "b").string()), std::string::npos);
  auto bad = buildDatasetShard(config_, root_ / "c", DatasetShard{2, 2});
  ASSERT_FALSE(bad.hasValue());
  EXPECT_NE(bad.status().message().find("2/2"), std::string::npos);
  auto missing = mergeDatasets({root_ / "nothing"}, root_ / "m3");
  ASSERT_FALSE(missing.hasValue());
  EXPECT_NE(missing.status().message().find("index.json is missing"), std::string::npos);
}

}  // namespace
}  // namespace orfield::observe
