// runServe with the real plugins on a tiny simulated town in closed loop: every cycle is recorded
// and the summary written; a planner that always fails stops the car every cycle without ending
// serve; a config with two methods needs --method, an unknown method and a missing driver are
// errors that say so, and a folder that holds an earlier serve.jsonl is refused.
#include "orfield/pipeline/runners/serve.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "experiment_run_fixture.hpp"

namespace orfield::pipeline {
namespace {

namespace fs = std::filesystem;

std::vector<nlohmann::json> records(const fs::path& file) {
  std::ifstream in(file);
  std::vector<nlohmann::json> out;
  for (std::string l; std::getline(in, l);) out.push_back(nlohmann::json::parse(l));
  return out;
}

class ServeTest : public test::ExperimentRunTest {
 protected:
  ServeTest() : ExperimentRunTest("serve") {
    std::ofstream(root_ / "tiny.yaml") << "seed: 3\ntown: {size_m: 150.0, block_m: 60.0}\n"
                                          "lidar: {model: livox_mid360, livox_points: 8000}\n";
  }

  config::Experiment load(const std::string& ablation, bool driver = true) {
    const std::string driver_block =
        driver ? "driver: {plugin: sim, config: tiny.yaml, closed_loop: true,\n"
                 "         route: tour, map_frame: town, ground_truth: false,\n"
                 "         frames: 100000}\n"
               : "";
    return loadExperimentText("name: tiny\nseed: 1\n" + driver_block +
                                  "observation: {free_space: labels}\n"
                                  "evaluation: {metrics: none}\n"
                                  "fields: {IOr: {plugin: initial}}\n"
                                  "planners: {Bez: {plugin: field_bezier}}\n"
                                  "ablation: " +
                                  ablation + "\n",
                              "serve.yaml");
  }

  core::Expected<ServeSummary> serve(const config::Experiment& e, const std::string& method,
                                     const std::string& out = "run") {
    ServeOptions options;
    options.out_dir = root_ / out;
    options.method = method;
    options.loop.max_cycles = 8;
    options.loop.deadline_ms = 10000.0;  // no cycle is late on any machine: outcomes are exact
    fs::create_directories(options.out_dir);
    return runServe(e, host_, options, logger_);
  }
};

TEST_F(ServeTest, EveryCycleOfTheSimInClosedLoopIsRecordedWithTheSummary) {
  auto s = serve(load("[[IOr, Bez]]"), "");
  ASSERT_TRUE(s.hasValue()) << s.status().message();
  EXPECT_EQ(s->end, ServeEnd::kMaxCycles);
  EXPECT_EQ(s->method, "IOr/Bez");
  EXPECT_EQ(s->frames, 8);
  EXPECT_EQ(s->paths, 8);
  EXPECT_EQ(s->stops, 1);  // the final one
  const auto rows = records(root_ / "run" / "serve.jsonl");
  ASSERT_EQ(rows.size(), 9u);
  for (int k = 0; k < 8; ++k) {
    EXPECT_EQ(rows[k]["frame"], k);
    EXPECT_EQ(rows[k]["outcome"], "path");
    EXPECT_GE(rows[k]["path_points"].get<int>(), 2);
  }
  EXPECT_EQ(rows[8]["outcome"], "end");
  EXPECT_EQ(rows[8]["sent"], "stop");
  for (const char* f : {"serve_summary.json", "config.yaml", "run.json"})
    EXPECT_TRUE(fs::exists(root_ / "run" / f)) << f;
  std::ifstream in(root_ / "run" / "serve_summary.json");
  const auto summary = nlohmann::json::parse(in);
  EXPECT_EQ(summary["frames"], 8);
  EXPECT_EQ(summary["end"], "max_cycles");
}

TEST_F(ServeTest, APlannerThatAlwaysFailsStopsTheCarEveryCycleAndServeGoesOn) {
  // Field-Bezier without a field fails every call.
  auto s = serve(load("[[none, Bez]]"), "Bez");
  ASSERT_TRUE(s.hasValue()) << s.status().message();
  EXPECT_EQ(s->end, ServeEnd::kMaxCycles);
  EXPECT_EQ(s->failed, 8);
  EXPECT_EQ(s->paths, 0);
  EXPECT_EQ(s->stops, 9);
  const auto rows = records(root_ / "run" / "serve.jsonl");
  ASSERT_EQ(rows.size(), 9u);
  EXPECT_EQ(rows[0]["sent"], "stop");
  EXPECT_NE(rows[0]["error"].get<std::string>().find("planner Bez"), std::string::npos)
      << rows[0]["error"];
}

TEST_F(ServeTest, TwoMethodsNeedMethodAndAnUnknownOneIsNamed) {
  const config::Experiment e = load("[[IOr, Bez], [none, Bez]]");
  auto two = serve(e, "", "a");
  ASSERT_FALSE(two.hasValue());
  EXPECT_NE(two.status().message().find("serve runs one method"), std::string::npos);
  EXPECT_NE(two.status().message().find("IOr/Bez, Bez"), std::string::npos)
      << two.status().message();
  auto unknown = serve(e, "Nope/Bez", "b");
  ASSERT_FALSE(unknown.hasValue());
  EXPECT_NE(unknown.status().message().find("--method 'Nope/Bez'"), std::string::npos)
      << unknown.status().message();
  EXPECT_TRUE(serve(e, "IOr/Bez", "c").hasValue());
}

TEST_F(ServeTest, NoDriverAndAnEarlierRecordAreRefused) {
  auto none = serve(load("[[IOr, Bez]]", false), "");
  ASSERT_FALSE(none.hasValue());
  EXPECT_NE(none.status().message().find("no driver"), std::string::npos);
  const config::Experiment e = load("[[IOr, Bez]]");
  ASSERT_TRUE(serve(e, "").hasValue());
  auto again = serve(e, "");
  ASSERT_FALSE(again.hasValue());
  EXPECT_NE(again.status().message().find("earlier serve"), std::string::npos);
}

}  // namespace
}  // namespace orfield::pipeline
