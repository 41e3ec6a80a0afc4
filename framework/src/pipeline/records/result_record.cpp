#include "orfield/pipeline/records/result_record.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "orfield/io/atomic_file.hpp"

#include "csv_text.hpp"

namespace orfield::pipeline {
namespace {

using nlohmann::json;

json metricJson(const eval::MetricResult& m) {
  if (!m.evaluated) return json{{"skipped", m.skip_reason}};
  return json{{"ade", m.ade_m}, {"fde", m.fde_m}, {"hit", m.hit_rate}, {"cov", m.coverage}};
}

// JSON has no NaN or inf: nlohmann writes them as null, and null reads back as NaN (a row with a
// non-finite value is kept, never dropped as unparsable).
double numberFrom(const json& v) {
  if (v.is_null()) return std::numeric_limits<double>::quiet_NaN();
  if (!v.is_number()) throw std::runtime_error("not a number: " + v.dump());
  return v.get<double>();
}

eval::MetricResult metricFrom(const json& j) {
  eval::MetricResult m;
  if (j.contains("skipped")) {
    m.skip_reason = j.at("skipped").get<std::string>();
    return m;
  }
  m.evaluated = true;
  m.ade_m = numberFrom(j.at("ade"));
  m.fde_m = numberFrom(j.at("fde"));
  m.hit_rate = numberFrom(j.at("hit"));
  m.coverage = numberFrom(j.at("cov"));
  return m;
}

}  // namespace

bool ResultRecord::failed() const {
  return status == "plan_failed" || status == "field_failed" || status == "observe_failed" ||
         status == "read_failed" || status == "failed";  // failed: plan_failed before issue 27
}

bool ResultRecord::hasNonFiniteMetric() const {
  for (const auto* set : {&paper, &arc_length}) {
    for (const eval::MetricResult& m : *set) {
      if (m.evaluated && !(std::isfinite(m.ade_m) && std::isfinite(m.fde_m) &&
                           std::isfinite(m.hit_rate) && std::isfinite(m.coverage))) {
        return true;
      }
    }
  }
  return false;
}

std::string toJsonLine(const ResultRecord& r) {
  json path = json::array();
  for (const Eigen::Vector2d& p : r.path.points) {
    path.push_back({std::round(p.x() * 1000.0) / 1000.0, std::round(p.y() * 1000.0) / 1000.0});
  }
  json j{{"sequence", r.sequence},
         {"frame", r.frame},
         {"pair", r.pair},
         {"field", r.field},
         {"planner", r.planner},
         {"category", r.category},
         {"status", r.status},
         {"message", r.message},
         {"ground_truth_length_m", r.ground_truth_length_m},
         {"ego", {r.ego_in_map.x, r.ego_in_map.y, r.ego_in_map.yaw}},
         {"path", path},
         {"times",
          {{"observe_ms", r.times.observe_ms},
           {"field_ms", r.times.field_ms},
           {"plan_ms", r.times.plan_ms},
           {"metrics_ms", r.times.metrics_ms},
           {"read_ms", r.times.read_ms},
           {"frame_ms", r.times.frame_ms}}}};
  for (std::size_t i = 0; i < kRadiiM.size(); ++i) {
    const std::string key = std::to_string(static_cast<int>(kRadiiM[i])) + "m";
    j["paper"][key] = metricJson(r.paper[i]);
    j["arc_length"][key] = metricJson(r.arc_length[i]);
  }
  return j.dump();
}

core::Expected<ResultRecord> fromJsonLine(const std::string& line) {
  try {
    const json j = json::parse(line);
    ResultRecord r;
    r.sequence = j.at("sequence").get<std::string>();
    r.frame = j.at("frame").get<std::int64_t>();
    r.pair = j.at("pair").get<int>();
    r.field = j.at("field").get<std::string>();
    r.planner = j.at("planner").get<std::string>();
    r.category = j.at("category").get<std::string>();
    r.status = j.at("status").get<std::string>();
    r.message = j.at("message").get<std::string>();
    r.ground_truth_length_m = numberFrom(j.at("ground_truth_length_m"));
    const json& ego = j.at("ego");
    r.ego_in_map = {numberFrom(ego.at(0)), numberFrom(ego.at(1)), numberFrom(ego.at(2))};
    for (const json& p : j.at("path")) {
      r.path.points.emplace_back(numberFrom(p.at(0)), numberFrom(p.at(1)));
    }
    const json& t = j.at("times");
    r.times = {numberFrom(t.at("observe_ms")), numberFrom(t.at("field_ms")),
               numberFrom(t.at("plan_ms")),    numberFrom(t.at("metrics_ms")),
               numberFrom(t.at("read_ms")),    numberFrom(t.at("frame_ms"))};
    for (std::size_t i = 0; i < kRadiiM.size(); ++i) {
      const std::string key = std::to_string(static_cast<int>(kRadiiM[i])) + "m";
      r.paper[i] = metricFrom(j.at("paper").at(key));
      r.arc_length[i] = metricFrom(j.at("arc_length").at(key));
    }
    return r;
  } catch (const std::exception& e) {
    return core::parseError(std::string("not a result record: ") + e.what());
  }
}

std::string csvHeader() {
  std::string h = "sequence,frame,field,planner,category,status";
  for (double r : kRadiiM) {
    const std::string s = "_" + std::to_string(static_cast<int>(r)) + "m";
    h += ",ade" + s + ",fde" + s + ",hitrate" + s + ",coverage" + s;
  }
  return h + ",observe_ms,field_ms,plan_ms,metrics_ms,read_ms,frame_ms,message";
}

std::string toCsvLine(const ResultRecord& r, eval::MetricDefinition d) {
  std::ostringstream o;
  o << csvField(r.sequence) << ',' << r.frame << ',' << csvField(r.field) << ','
    << csvField(r.planner) << ',' << r.category << ',' << r.status;
  for (const eval::MetricResult& m : r.metrics(d)) {
    if (m.evaluated) {
      o << ',' << csvNumber(m.ade_m, 4) << ',' << csvNumber(m.fde_m, 4) << ','
        << csvNumber(m.hit_rate, 0) << ',' << csvNumber(m.coverage, 4);
    } else {
      o << ",,,,";
    }
  }
  o << ',' << csvNumber(r.times.observe_ms, 3) << ',' << csvNumber(r.times.field_ms, 3) << ','
    << csvNumber(r.times.plan_ms, 3) << ',' << csvNumber(r.times.metrics_ms, 3) << ','
    << csvNumber(r.times.read_ms, 3) << ',' << csvNumber(r.times.frame_ms, 3) << ','
    << csvField(r.message);
  return o.str();
}

RowFormat<ResultRecord> resultRowFormat(eval::MetricDefinition definition) {
  RowFormat<ResultRecord> f;
  f.log = "metrics.jsonl";
  f.line = [](const ResultRecord& r) { return toJsonLine(r); };
  f.parse = [](const std::string& line) { return fromJsonLine(line); };
  f.unit = [](const ResultRecord& r) { return frameUnit(r.sequence, r.frame); };
  f.sort = sortRecords;
  f.table = "results.csv";
  f.table_header = csvHeader();
  f.table_line = [definition](const ResultRecord& r) { return toCsvLine(r, definition); };
  return f;
}

std::string frameUnit(const std::string& sequence, std::int64_t frame) {
  return sequence + '\n' + std::to_string(frame);
}

core::Expected<ReadRecords> readRecords(const std::filesystem::path& jsonl) {
  return readLog(jsonl, resultRowFormat(eval::MetricDefinition::kPaper));
}

void sortRecords(std::vector<ResultRecord>* records) {
  auto key = [](const ResultRecord& r) { return std::tie(r.sequence, r.frame, r.pair); };
  std::stable_sort(records->begin(), records->end(),
                   [&](const ResultRecord& a, const ResultRecord& b) { return key(a) < key(b); });
  records->erase(
      std::unique(records->begin(), records->end(),
                  [&](const ResultRecord& a, const ResultRecord& b) { return key(a) == key(b); }),
      records->end());
}

core::Status writeRecordFiles(const std::filesystem::path& dir,
                              const std::vector<ResultRecord>& records,
                              eval::MetricDefinition definition) {
  return writeLog(dir, resultRowFormat(definition), records);
}

}  // namespace orfield::pipeline
