// DriveRecord: the outcome of one closed-loop drive (`orfield drive`): one method (field x
// planner) driving one scene from one starting position until the tour's end or the time limit.
// Trajectories are in the scene's map frame (the town's ENU frame) [m]; times are simulated
// seconds unless named _ms (wall clock of the planning cycle). drive.jsonl holds one record per
// line (the source of truth, with the trajectories); drive.csv is its table.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "orfield/core/expected.hpp"
#include "orfield/core/frame.hpp"
#include "orfield/core/path.hpp"
#include "orfield/export.hpp"
#include "orfield/pipeline/records/record_log.hpp"

namespace orfield::pipeline {

// The radii of the drive.csv Coverage columns [m]; the curve in the pictures runs 2.0 to 5.0 m
// every 0.1 m (the paper's online test).
inline constexpr std::array<double, 4> kDriveCoverageRadiiM = {2.0, 3.0, 4.0, 5.0};
inline constexpr std::array<const char*, 4> kInterventionCauses = {"off_road", "collision",
                                                                   "off_route", "no_progress"};

struct ORFIELD_API DriveRecord {
  std::string method, field, planner;  // method = Experiment::methodName(field, planner)
  int pair = 0;                        // index of the method in the drive config
  std::string scene;                   // scene id of the drive config
  int start = 0;                       // index of the starting position in the scene
  std::string status = "ok";           // ok | failed (the drive could not run: see message)
  std::string message;
  std::string end;          // finished (tour driven to its end) | time_limit | failed
  double distance_m = 0.0;  // driven, interventions' jumps excluded
  double duration_s = 0.0;  // simulated
  std::map<std::string, int> interventions = {
      {"off_road", 0}, {"collision", 0}, {"off_route", 0}, {"no_progress", 0}};  // by cause
  std::array<double, 4> coverage{};                          // at kDriveCoverageRadiiM, in [0, 1]
  std::vector<double> coverage_curve;                        // r = 2.0, 2.1, ..., 5.0 m (31 values)
  double cross_track_mean_m = 0.0, cross_track_max_m = 0.0;  // to the lane centre
  int cycles = 0, late_cycles = 0;                           // planning cycles; > budget
  double cycle_median_ms = 0.0, cycle_max_ms = 0.0;          // observation + field + plan
  double realtime_factor = 1.0;  // simulated compute time = measured x factor (0: not counted)
  core::Path driven;             // the vehicle's trajectory, every 0.5 m
  core::Path reference;          // the scene's reference (a perfect manual drive)
  core::Path route;              // the noisy OSM route the vehicle followed
  std::vector<core::Intervention> events;

  int interventionCount() const;  // over every cause
};

ORFIELD_API std::string toJsonLine(const DriveRecord& record);  // no trailing newline
ORFIELD_API core::Expected<DriveRecord> driveRecordFromJsonLine(const std::string& line);
ORFIELD_API std::string driveCsvHeader();
ORFIELD_API std::string toCsvLine(const DriveRecord& record);

using ReadDriveRecords = LogRows<DriveRecord>;
// Reads a drive.jsonl; a missing file gives no records.
ORFIELD_API core::Expected<ReadDriveRecords> readDriveRecords(const std::filesystem::path& jsonl);

// Sorts by (pair, scene, start) and removes duplicates of that key (the first one wins).
ORFIELD_API void sortDriveRecords(std::vector<DriveRecord>* records);

// The drives in the record log: drive.jsonl (the source of truth) and drive.csv; a unit is one
// drive (driveUnit); sorted as sortDriveRecords.
ORFIELD_API RowFormat<DriveRecord> driveRowFormat();
ORFIELD_API std::string driveUnit(int pair, const std::string& scene, int start);

// Writes drive.jsonl and drive.csv of `records` atomically into `dir` (in the given order).
ORFIELD_API core::Status writeDriveRecordFiles(const std::filesystem::path& dir,
                                               const std::vector<DriveRecord>& records);

}  // namespace orfield::pipeline
