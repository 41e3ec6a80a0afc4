// The one record log of the run folders (records/record_log.hpp) on a small row type: a second
// writer is refused naming the holder, a resumed log skips its complete units and appends the
// rest, a partial last line is dropped, the table is written beside the log, shards (Shard::owns)
// merge into the rows of one run.
#include "orfield/pipeline/records/record_log.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <tuple>

#include <spdlog/spdlog.h>

#include "orfield/pipeline/settings/selection.hpp"

namespace orfield::pipeline {
namespace {

namespace fs = std::filesystem;

// A unit ("u3") holds two rows (part 0 and 1).
struct Row {
  std::string unit;
  int part = 0;
  int value = 0;
};

RowFormat<Row> rowFormat() {
  RowFormat<Row> f;
  f.log = "rows.jsonl";
  f.line = [](const Row& r) {
    return r.unit + " " + std::to_string(r.part) + " " + std::to_string(r.value);
  };
  f.parse = [](const std::string& line) -> core::Expected<Row> {
    std::istringstream in(line);
    Row r;
    std::string end;
    if (!(in >> r.unit >> r.part >> r.value) || (in >> end) || r.unit.size() < 2)
      return core::parseError("not a row: " + line);
    return r;
  };
  f.unit = [](const Row& r) { return r.unit; };
  f.sort = [](std::vector<Row>* rows) {
    auto key = [](const Row& r) { return std::make_tuple(std::stoi(r.unit.substr(1)), r.part); };
    std::stable_sort(rows->begin(), rows->end(),
                     [&](const Row& a, const Row& b) { return key(a) < key(b); });
    rows->erase(std::unique(rows->begin(), rows->end(),
                            [&](const Row& a, const Row& b) { return key(a) == key(b); }),
                rows->end());
  };
  f.table = "rows.csv";
  f.table_header = "unit,part,value";
  f.table_line = [](const Row& r) {
    return r.unit + "," + std::to_string(r.part) + "," + std::to_string(r.value);
  };
  return f;
}

std::vector<Row> unitRows(int u) {
  return {{"u" + std::to_string(u), 0, 10 * u}, {"u" + std::to_string(u), 1, 10 * u + 1}};
}

std::string text(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The rows of units whose two parts are both held.
std::vector<Row> completeUnits(const std::vector<Row>& rows) {
  std::vector<Row> kept;
  for (const Row& r : rows) {
    if (std::count_if(rows.begin(), rows.end(), [&](const Row& o) { return o.unit == r.unit; }) ==
        2)
      kept.push_back(r);
  }
  return kept;
}

// Runs units [0, n) of shard `shard` into `dir` with one log, as a runner does.
core::Expected<LogRows<Row>> runUnits(const fs::path& dir, int n, Shard shard = {},
                                      std::vector<int>* ran = nullptr) {
  auto log = RecordLog<Row>::open(dir, rowFormat());
  if (!log) return log.status();
  ORFIELD_RETURN_IF_ERROR(log->resume(completeUnits(log->held().records)));
  for (int u = 0; u < n; ++u) {
    if (!shard.owns(u) || log->done("u" + std::to_string(u))) continue;
    if (ran) ran->push_back(u);
    ORFIELD_RETURN_IF_ERROR(log->append(unitRows(u)));
  }
  return log->finish();
}

class RecordLogTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::path(::testing::TempDir()) / ("orfield_record_log_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "run");
  }
  void TearDown() override { fs::remove_all(root_); }
  fs::path root_;
};

TEST_F(RecordLogTest, ASecondWriterIsRefusedNamingTheHolder) {
  auto first = RecordLog<Row>::open(root_ / "run", rowFormat());
  ASSERT_TRUE(first.hasValue()) << first.status().message();
  auto second = RecordLog<Row>::open(root_ / "run", rowFormat());
  ASSERT_FALSE(second.hasValue());
  EXPECT_EQ(second.status().code(), core::StatusCode::kFailedPrecondition);
  EXPECT_NE(second.status().message().find("pid " + std::to_string(::getpid())), std::string::npos)
      << second.status().message();
}

TEST_F(RecordLogTest, AppendedUnitsAreWrittenSortedWithTheTableBesideTheLog) {
  {
    auto log = RecordLog<Row>::open(root_ / "run", rowFormat());
    ASSERT_TRUE(log.hasValue());
    ASSERT_TRUE(log->resume({}).isOk());
    ASSERT_TRUE(log->append(unitRows(2)).isOk());
    ASSERT_TRUE(log->append(unitRows(1)).isOk());
    // Each append is on disk at once (one flushed write), before finish().
    EXPECT_EQ(text(root_ / "run" / "rows.jsonl"), "u2 0 20\nu2 1 21\nu1 0 10\nu1 1 11\n");
    auto all = log->finish();
    ASSERT_TRUE(all.hasValue());
    EXPECT_EQ(all->records.size(), 4u);
  }
  EXPECT_EQ(text(root_ / "run" / "rows.jsonl"), "u1 0 10\nu1 1 11\nu2 0 20\nu2 1 21\n");
  EXPECT_EQ(text(root_ / "run" / "rows.csv"),
            "unit,part,value\nu1,0,10\nu1,1,11\nu2,0,20\nu2,1,21\n");
}

TEST_F(RecordLogTest, AResumedLogSkipsCompleteUnitsAndAppendsTheRest) {
  std::vector<int> ran;
  ASSERT_TRUE(runUnits(root_ / "run", 3, {}, &ran).hasValue());
  EXPECT_EQ(ran, (std::vector<int>{0, 1, 2}));
  // A killed run: unit 3 half written, its second line cut in the middle.
  {
    std::ofstream out(root_ / "run" / "rows.jsonl", std::ios::app);
    out << "u3 0 30\nu3 1";
  }
  ran.clear();
  auto all = runUnits(root_ / "run", 5, {}, &ran);
  ASSERT_TRUE(all.hasValue()) << all.status().message();
  EXPECT_EQ(ran, (std::vector<int>{3, 4}));  // the partial unit again, then the new one
  EXPECT_EQ(all->dropped_lines, 0);
  ASSERT_EQ(all->records.size(), 10u);
  EXPECT_EQ(text(root_ / "run" / "rows.jsonl").find("u3 1\n"), std::string::npos);
  auto log = RecordLog<Row>::open(root_ / "run", rowFormat());
  ASSERT_TRUE(log.hasValue());
  EXPECT_EQ(log->held().records.size(), 10u);
  EXPECT_EQ(log->held().dropped_lines, 0);
}

TEST_F(RecordLogTest, APartialLastLineIsCountedWhenRead) {
  {
    std::ofstream out(root_ / "run" / "rows.jsonl");
    out << "u0 0 0\nu0 1 1\nu1 0";
  }
  auto log = RecordLog<Row>::open(root_ / "run", rowFormat());
  ASSERT_TRUE(log.hasValue());
  EXPECT_EQ(log->held().records.size(), 2u);
  EXPECT_EQ(log->held().dropped_lines, 1);
}

TEST_F(RecordLogTest, EveryUnitBelongsToExactlyOneShard) {
  for (int n = 1; n <= 4; ++n) {
    for (int u = 0; u < 10; ++u) {
      int owners = 0;
      for (int i = 0; i < n; ++i) owners += Shard{i, n}.owns(u) ? 1 : 0;
      EXPECT_EQ(owners, 1) << "unit " << u << " of " << n << " shards";
    }
  }
}

TEST_F(RecordLogTest, TwoShardsMergeIntoTheRowsOfOneRun) {
  ASSERT_TRUE(runUnits(root_ / "run", 7).hasValue());
  std::vector<fs::path> shards;
  for (int i = 0; i < 2; ++i) {
    shards.push_back(root_ / ("s" + std::to_string(i)));
    fs::create_directories(shards.back());
    std::vector<int> ran;
    ASSERT_TRUE(runUnits(shards.back(), 7, {i, 2}, &ran).hasValue());
    EXPECT_EQ(ran.size(), i == 0 ? 4u : 3u);
  }
  fs::create_directories(root_ / "merged");
  ASSERT_TRUE(checkShardsIdle(shards, root_ / "merged").isOk());
  std::size_t duplicates = 99;
  auto merged =
      mergeLogs(shards, rowFormat(), root_ / "merged", *spdlog::default_logger(), &duplicates);
  ASSERT_TRUE(merged.hasValue()) << merged.status().message();
  EXPECT_EQ(duplicates, 0u);
  EXPECT_EQ(text(root_ / "merged" / "rows.jsonl"), text(root_ / "run" / "rows.jsonl"));
  EXPECT_EQ(text(root_ / "merged" / "rows.csv"), text(root_ / "run" / "rows.csv"));
  // A shard given twice: its rows are kept once and counted.
  auto twice = mergeLogs(std::vector<fs::path>{shards[0], shards[1], shards[0]}, rowFormat(),
                         root_ / "merged", *spdlog::default_logger(), &duplicates);
  ASSERT_TRUE(twice.hasValue());
  EXPECT_EQ(duplicates, 8u);
  EXPECT_EQ(text(root_ / "merged" / "rows.jsonl"), text(root_ / "run" / "rows.jsonl"));
}

TEST_F(RecordLogTest, AMergeRefusesAShardStillBeingWritten) {
  fs::create_directories(root_ / "s0");
  auto writer = RecordLog<Row>::open(root_ / "s0", rowFormat());
  ASSERT_TRUE(writer.hasValue());
  const core::Status st = checkShardsIdle({root_ / "s0"}, root_ / "merged");
  EXPECT_EQ(st.code(), core::StatusCode::kFailedPrecondition);
  EXPECT_NE(st.message().find("still running"), std::string::npos) << st.message();
}

}  // namespace
}  // namespace orfield::pipeline
