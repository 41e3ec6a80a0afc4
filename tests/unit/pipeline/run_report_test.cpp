// report.html and the per-category rows of summary.md: the summaries' markdown becomes HTML
// tables; the report shows every picture of viz/ by a relative path that exists in the folder
// (fused first); writeSummaries writes it; and the category table has a row for every manoeuvre
// category, with 0 frames where the run has none.
#include "orfield/pipeline/reports/run_report.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "orfield/pipeline/reports/summary.hpp"

namespace orfield::pipeline {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& file) {
  std::ifstream in(file);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path tempDir(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) /
                       ("orfield_run_report_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir / "viz");
  return dir;
}

std::vector<ResultRecord> records(const std::vector<std::string>& categories) {
  std::vector<ResultRecord> out;
  for (std::size_t f = 0; f < categories.size(); ++f) {
    for (int pair = 0; pair < 2; ++pair) {
      ResultRecord r;
      r.sequence = "00";
      r.frame = static_cast<std::int64_t>(f);
      r.pair = pair;
      r.field = pair == 0 ? "none" : "IOr";
      r.planner = pair == 0 ? "Mo" : "Bez";
      r.category = categories[f];
      r.status = "ok";
      for (auto* m : {&r.paper, &r.arc_length}) {
        for (eval::MetricResult& x : *m) {
          x.evaluated = true;
          x.ade_m = 1.0 + pair;
          x.fde_m = 2.0 + pair;
          x.hit_rate = 0.5;
          x.coverage = 0.5;
        }
      }
      out.push_back(r);
    }
  }
  return out;
}

RunInfo info() {
  RunInfo i;
  i.name = "report_test";
  i.pairs = {{"none", "Mo"}, {"IOr", "Bez"}};
  return i;
}

TEST(MarkdownToHtml, TablesHeadingsBoldAndCodeBecomeHtml) {
  const std::string html = markdownToHtml(
      "# run: summary\n\nSome `code` and <b>.\n\n| a | b |\n|---|---|\n| 1 | **2** |\n");
  EXPECT_NE(html.find("<h1>run: summary</h1>"), std::string::npos) << html;
  EXPECT_NE(html.find("<code>code</code>"), std::string::npos) << html;
  EXPECT_NE(html.find("&lt;b&gt;"), std::string::npos) << html;
  EXPECT_NE(html.find("<tr><th>a</th><th>b</th></tr>"), std::string::npos) << html;
  EXPECT_NE(html.find("<tr><td>1</td><td><b>2</b></td></tr>"), std::string::npos) << html;
  EXPECT_EQ(html.find("---"), std::string::npos) << html;
}

TEST(RunReport, ShowsEveryPictureOfTheFolderByARelativePathThatExists) {
  const fs::path dir = tempDir("pictures");
  for (const char* name : {"00_000100_plan_Mo.png", "00_000000_field_IOr.png",
                           "00_000000_paths.png", "fused_00.png"}) {
    std::ofstream(dir / "viz" / name) << "png";
  }
  std::ofstream(dir / "viz" / "00_000000_paths.md") << "not a picture";
  std::ofstream(dir / "summary.md")
      << "# demo: ablation summary\n\n| x | y |\n|---|---|\n| 1 | 2 |\n";
  ASSERT_TRUE(writeRunReport(dir).isOk());
  const std::string html = read(dir / "report.html");
  EXPECT_NE(html.find("<title>demo: ablation summary</title>"), std::string::npos);
  const std::regex img("<img src=\"([^\"]+)\"");
  std::vector<std::string> srcs;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), img); it != std::sregex_iterator();
       ++it) {
    srcs.push_back((*it)[1]);
  }
  ASSERT_EQ(srcs.size(), 4u) << html;
  EXPECT_EQ(srcs.front(), "viz/fused_00.png");
  for (const std::string& s : srcs) {
    EXPECT_FALSE(fs::path(s).is_absolute()) << s;
    EXPECT_TRUE(fs::exists(dir / s)) << s;
  }
  EXPECT_EQ(reportPictures(dir), srcs);
  EXPECT_EQ(html.find("http"), std::string::npos);  // nothing outside the folder
  fs::remove_all(dir);
}

TEST(RunReport, WriteSummariesWritesItWithTheTablesAndACategoryRowForEveryManoeuvre) {
  const fs::path dir = tempDir("summaries");
  ASSERT_TRUE(
      writeSummaries(dir, records({"keep_straight", "turn_left", "keep_straight"}), info()).isOk());
  const std::string md = read(dir / "summary.md");
  for (const char* row : {"| keep_straight | 2 |", "| turn_left | 1 |", "| turn_right | 0 |",
                          "| uturn_left | 0 |", "| uturn_right | 0 |", "| all | 3 |"}) {
    EXPECT_NE(md.find(row), std::string::npos) << row << "\n" << md;
  }
  EXPECT_NE(md.find("| turn_right | 0 | - / - / - | - / - / - |"), std::string::npos) << md;
  const std::string html = read(dir / "report.html");
  EXPECT_NE(html.find("<td>uturn_right</td>"), std::string::npos);
  EXPECT_NE(html.find("timing"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace orfield::pipeline
