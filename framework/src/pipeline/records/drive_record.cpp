// drive.jsonl and drive.csv of `orfield drive`. Non-finite numbers are written as JSON null (a
// NaN in a trajectory breaks the polyline) and read back as NaN, so the files are valid JSON.
#include "orfield/pipeline/records/drive_record.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <type_traits>

#include "orfield/io/atomic_file.hpp"

#include "csv_text.hpp"

namespace orfield::pipeline {
namespace {

using nlohmann::json;

json numberJson(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

// Trajectories to the millimetre: enough for metres-scale maps, a third of the file size.
json coordinateJson(double v) {
  return std::isfinite(v) ? json(std::round(v * 1000.0) / 1000.0) : json(nullptr);
}

json pathJson(const core::Path& path) {
  json out = json::array();
  for (const Eigen::Vector2d& p : path.points) {
    out.push_back({coordinateJson(p.x()), coordinateJson(p.y())});
  }
  return out;
}

json eventsJson(const std::vector<core::Intervention>& events) {
  json out = json::array();
  for (const core::Intervention& e : events) {
    out.push_back({{"stamp_s", numberJson(e.stamp_s)},
                   {"position", {numberJson(e.position_m.x()), numberJson(e.position_m.y())}},
                   {"cause", e.cause},
                   {"detail", e.detail}});
  }
  return out;
}

// Readers that name the key at fault.
const json& at(const json& j, const std::string& key) {
  if (!j.is_object()) throw std::runtime_error("expected an object holding '" + key + "'");
  const auto it = j.find(key);
  if (it == j.end()) throw std::runtime_error("missing key '" + key + "'");
  return *it;
}

double numberFrom(const json& v, const std::string& key) {
  if (v.is_null()) return std::numeric_limits<double>::quiet_NaN();
  if (!v.is_number()) throw std::runtime_error("'" + key + "' is not a number: " + v.dump());
  return v.get<double>();
}

template <class T>
T get(const json& j, const std::string& key) {
  const json& v = at(j, key);
  if constexpr (std::is_same_v<T, double>) {
    return numberFrom(v, key);
  } else if constexpr (std::is_same_v<T, int>) {
    if (!v.is_number_integer()) throw std::runtime_error("'" + key + "' is not an integer");
    return v.get<int>();
  } else {
    if (!v.is_string()) throw std::runtime_error("'" + key + "' is not a string");
    return v.get<std::string>();
  }
}

Eigen::Vector2d pointFrom(const json& p, const std::string& key) {
  if (!p.is_array() || p.size() != 2) {
    throw std::runtime_error("'" + key + "' holds a point that is not [x, y]: " + p.dump());
  }
  return {numberFrom(p[0], key), numberFrom(p[1], key)};
}

core::Path pathFrom(const json& j, const std::string& key) {
  const json& a = at(j, key);
  if (!a.is_array()) throw std::runtime_error("'" + key + "' is not an array");
  core::Path path;
  path.points.reserve(a.size());
  for (const json& p : a) path.points.push_back(pointFrom(p, key));
  return path;
}

std::vector<double> numbersFrom(const json& j, const std::string& key) {
  const json& a = at(j, key);
  if (!a.is_array()) throw std::runtime_error("'" + key + "' is not an array");
  std::vector<double> out;
  for (const json& v : a) out.push_back(numberFrom(v, key));
  return out;
}

std::vector<core::Intervention> eventsFrom(const json& j) {
  const json& a = at(j, "events");
  if (!a.is_array()) throw std::runtime_error("'events' is not an array");
  std::vector<core::Intervention> out;
  for (const json& e : a) {
    core::Intervention i;
    i.stamp_s = get<double>(e, "stamp_s");
    i.position_m = pointFrom(at(e, "position"), "events.position");
    i.cause = get<std::string>(e, "cause");
    i.detail = get<std::string>(e, "detail");
    out.push_back(std::move(i));
  }
  return out;
}

std::map<std::string, int> interventionsFrom(const json& j) {
  const json& o = at(j, "interventions");
  std::map<std::string, int> out;
  for (const char* cause : kInterventionCauses) out[cause] = get<int>(o, cause);
  for (const auto& [cause, n] : o.items()) {
    if (!n.is_number_integer())
      throw std::runtime_error("interventions '" + cause + "' is not an integer");
    out[cause] = n.get<int>();
  }
  return out;
}

void readOutcome(const json& j, DriveRecord* r) {
  r->distance_m = get<double>(j, "distance_m");
  r->duration_s = get<double>(j, "duration_s");
  r->interventions = interventionsFrom(j);
  const std::vector<double> coverage = numbersFrom(j, "coverage");
  if (coverage.size() != r->coverage.size()) {
    throw std::runtime_error("'coverage' holds " + std::to_string(coverage.size()) +
                             " values, not " + std::to_string(r->coverage.size()));
  }
  std::copy(coverage.begin(), coverage.end(), r->coverage.begin());
  r->coverage_curve = numbersFrom(j, "coverage_curve");
  r->cross_track_mean_m = get<double>(j, "cross_track_mean_m");
  r->cross_track_max_m = get<double>(j, "cross_track_max_m");
  r->cycles = get<int>(j, "cycles");
  r->late_cycles = get<int>(j, "late_cycles");
  r->cycle_median_ms = get<double>(j, "cycle_median_ms");
  r->cycle_max_ms = get<double>(j, "cycle_max_ms");
  r->realtime_factor = get<double>(j, "realtime_factor");
}

int countOf(const DriveRecord& r, const std::string& cause) {
  const auto it = r.interventions.find(cause);
  return it == r.interventions.end() ? 0 : it->second;
}

}  // namespace

int DriveRecord::interventionCount() const {
  int n = 0;
  for (const auto& [cause, count] : interventions) n += count;
  return n;
}

std::string toJsonLine(const DriveRecord& r) {
  json interventions = json::object();
  for (const char* cause : kInterventionCauses) interventions[cause] = countOf(r, cause);
  for (const auto& [cause, n] : r.interventions) interventions[cause] = n;
  json coverage = json::array(), curve = json::array();
  for (double c : r.coverage) coverage.push_back(numberJson(c));
  for (double c : r.coverage_curve) curve.push_back(numberJson(c));
  const json j{{"method", r.method},
               {"field", r.field},
               {"planner", r.planner},
               {"pair", r.pair},
               {"scene", r.scene},
               {"start", r.start},
               {"status", r.status},
               {"message", r.message},
               {"end", r.end},
               {"distance_m", numberJson(r.distance_m)},
               {"duration_s", numberJson(r.duration_s)},
               {"interventions", interventions},
               {"coverage", coverage},
               {"coverage_curve", curve},
               {"cross_track_mean_m", numberJson(r.cross_track_mean_m)},
               {"cross_track_max_m", numberJson(r.cross_track_max_m)},
               {"cycles", r.cycles},
               {"late_cycles", r.late_cycles},
               {"cycle_median_ms", numberJson(r.cycle_median_ms)},
               {"cycle_max_ms", numberJson(r.cycle_max_ms)},
               {"realtime_factor", numberJson(r.realtime_factor)},
               {"events", eventsJson(r.events)},
               {"driven", pathJson(r.driven)},
               {"reference", pathJson(r.reference)},
               {"route", pathJson(r.route)}};
  return j.dump();
}

core::Expected<DriveRecord> driveRecordFromJsonLine(const std::string& line) {
  try {
    const json j = json::parse(line);
    DriveRecord r;
    r.method = get<std::string>(j, "method");
    r.field = get<std::string>(j, "field");
    r.planner = get<std::string>(j, "planner");
    r.pair = get<int>(j, "pair");
    r.scene = get<std::string>(j, "scene");
    r.start = get<int>(j, "start");
    r.status = get<std::string>(j, "status");
    r.message = get<std::string>(j, "message");
    r.end = get<std::string>(j, "end");
    readOutcome(j, &r);
    r.events = eventsFrom(j);
    r.driven = pathFrom(j, "driven");
    r.reference = pathFrom(j, "reference");
    r.route = pathFrom(j, "route");
    return r;
  } catch (const std::exception& e) {
    return core::parseError(std::string("not a drive record: ") + e.what());
  }
}

std::string driveCsvHeader() {
  std::string h = "method,scene,start,status,end,distance_m,duration_s,interventions";
  for (const char* cause : kInterventionCauses) h += std::string(",") + cause;
  for (double r : kDriveCoverageRadiiM)
    h += ",coverage_" + std::to_string(static_cast<int>(r)) + "m";
  return h +
         ",cross_track_mean_m,cross_track_max_m,cycles,late_cycles,cycle_median_ms,cycle_max_ms,"
         "realtime_factor,message";
}

std::string toCsvLine(const DriveRecord& r) {
  std::ostringstream o;
  o << csvField(r.method) << ',' << csvField(r.scene) << ',' << r.start << ',' << csvField(r.status)
    << ',' << csvField(r.end) << ',' << csvNumber(r.distance_m, 2) << ','
    << csvNumber(r.duration_s, 2) << ',' << r.interventionCount();
  for (const char* cause : kInterventionCauses) o << ',' << countOf(r, cause);
  for (double c : r.coverage) o << ',' << csvNumber(c, 4);
  o << ',' << csvNumber(r.cross_track_mean_m, 3) << ',' << csvNumber(r.cross_track_max_m, 3) << ','
    << r.cycles << ',' << r.late_cycles << ',' << csvNumber(r.cycle_median_ms, 3) << ','
    << csvNumber(r.cycle_max_ms, 3) << ',' << csvNumber(r.realtime_factor, 3) << ','
    << csvField(r.message);
  return o.str();
}

RowFormat<DriveRecord> driveRowFormat() {
  RowFormat<DriveRecord> f;
  f.log = "drive.jsonl";
  f.line = [](const DriveRecord& r) { return toJsonLine(r); };
  f.parse = [](const std::string& line) { return driveRecordFromJsonLine(line); };
  f.unit = [](const DriveRecord& r) { return driveUnit(r.pair, r.scene, r.start); };
  f.sort = sortDriveRecords;
  f.table = "drive.csv";
  f.table_header = driveCsvHeader();
  f.table_line = [](const DriveRecord& r) { return toCsvLine(r); };
  return f;
}

std::string driveUnit(int pair, const std::string& scene, int start) {
  return std::to_string(pair) + '\n' + scene + '\n' + std::to_string(start);
}

core::Expected<ReadDriveRecords> readDriveRecords(const std::filesystem::path& jsonl) {
  return readLog(jsonl, driveRowFormat());
}

void sortDriveRecords(std::vector<DriveRecord>* records) {
  auto key = [](const DriveRecord& r) { return std::tie(r.pair, r.scene, r.start); };
  std::stable_sort(records->begin(), records->end(),
                   [&](const DriveRecord& a, const DriveRecord& b) { return key(a) < key(b); });
  records->erase(
      std::unique(records->begin(), records->end(),
                  [&](const DriveRecord& a, const DriveRecord& b) { return key(a) == key(b); }),
      records->end());
}

core::Status writeDriveRecordFiles(const std::filesystem::path& dir,
                                   const std::vector<DriveRecord>& records) {
  return writeLog(dir, driveRowFormat(), records);
}

}  // namespace orfield::pipeline
