// results.csv rows: one line per record whatever its message holds, with the header's columns.
#include "orfield/pipeline/records/result_record.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace orfield::pipeline {
namespace {

// The number of cells of a CSV line (commas outside quotes, plus one).
std::size_t cells(const std::string& line) {
  std::size_t n = 1;
  bool quoted = false;
  for (char c : line) {
    if (c == '"') quoted = !quoted;
    if (c == ',' && !quoted) ++n;
  }
  return n;
}

TEST(ResultRecordCsv, AMessageWithLineBreaksQuotesAndCommasStaysOneRowOfTheHeadersColumns) {
  ResultRecord r;
  r.sequence = "00";
  r.frame = 7;
  r.field = "IOr";
  r.planner = "Bez";
  r.status = "failed";
  r.message = "planner said \"no\",\r\nthen\rstopped";  // a Windows line end and a lone CR
  const std::string row = toCsvLine(r, eval::MetricDefinition::kPaper);
  EXPECT_EQ(row.find('\n'), std::string::npos) << row;
  EXPECT_EQ(row.find('\r'), std::string::npos) << row;
  EXPECT_NE(row.find("\"planner said \"\"no\"\",  then stopped\""), std::string::npos) << row;
  EXPECT_EQ(cells(row), cells(csvHeader()));
}

}  // namespace
}  // namespace orfield::pipeline
