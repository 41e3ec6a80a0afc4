#include "orfield/pipeline/runners/drive.hpp"

#include <algorithm>
#include <any>
#include <cmath>
#include <limits>
#include <optional>

#include "orfield/config/yaml_util.hpp"
#include "orfield/eval/coverage.hpp"
#include "orfield/io/atomic_file.hpp"
#include "orfield/observe/observer.hpp"
#include "orfield/pipeline/records/drive_record.hpp"
#include "orfield/pipeline/records/record_log.hpp"
#include "orfield/pipeline/records/run_info.hpp"
#include "orfield/pipeline/reports/drive_report.hpp"
#include "orfield/pipeline/runners/progress.hpp"
#include "orfield/pipeline/settings/drive_settings.hpp"
#include "orfield/pipeline/stages/frame_stages.hpp"
#include "orfield/pipeline/stages/frame_stream.hpp"
#include "orfield/pipeline/stages/method_step.hpp"
#include "orfield/pipeline/stages/run_setup.hpp"
#include "orfield/sim/sim_config.hpp"

#include "../records/numbers.hpp"
#include "../stages/elapsed.hpp"

namespace fs = std::filesystem;

namespace orfield::pipeline {
namespace {

// One drive: a method (pair index) on a scene from a start.
struct DriveUnit {
  int pair = 0;
  const DriveScene* scene = nullptr;
  int start = 0;
  std::string key() const { return driveUnit(pair, scene->id, start); }  // its log unit
};

core::Expected<DriveSettings> driveSettingsOf(const config::Experiment& experiment,
                                              const DriveOptions& options) {
  if (!experiment.drive || experiment.drive.IsNull()) {
    return core::failedPrecondition(experiment.file.string() +
                                    ": no drive: section (scenes to drive; see configs/drive/)");
  }
  auto s = DriveSettings::fromYaml(experiment.drive, experiment.file.parent_path());
  if (!s) return s.status().withContext(experiment.file.string());
  if (options.time_limit_s) s->time_limit_s = *options.time_limit_s;
  if (options.realtime_factor) s->realtime_factor = *options.realtime_factor;
  if (options.starts) s->starts = std::min(s->starts, *options.starts);
  ORFIELD_RETURN_IF_ERROR(s->validate().withContext("drive options"));
  if (!experiment.driver || experiment.driver->type != "sim") {
    return core::failedPrecondition(experiment.file.string() +
                                    ": orfield drive needs the sim driver (driver: {plugin: sim})");
  }
  return s;
}

core::Expected<std::vector<DriveUnit>> listUnits(const RunSetup& setup,
                                                 const DriveSettings& settings,
                                                 const DriveOptions& options, int starts) {
  std::vector<const DriveScene*> scenes;
  for (const DriveScene& s : settings.scenes) {
    if (options.scenes.empty() ||
        std::find(options.scenes.begin(), options.scenes.end(), s.id) != options.scenes.end())
      scenes.push_back(&s);
  }
  for (const std::string& id : options.scenes) {
    if (std::none_of(settings.scenes.begin(), settings.scenes.end(),
                     [&](const DriveScene& s) { return s.id == id; }))
      return core::invalidArgument("--scene '" + id + "': no such scene in drive.scenes");
  }
  std::vector<DriveUnit> units;
  for (std::size_t m = 0; m < setup.pairs.size(); ++m)
    for (const DriveScene* s : scenes)
      for (int k = 0; k < starts; ++k) units.push_back({static_cast<int>(m), s, k});
  return units;
}

// The experiment with its sim driver set up for one drive.
config::Experiment driveExperiment(const config::Experiment& experiment, const DriveUnit& unit,
                                   const DriveSettings& settings) {
  config::Experiment e = experiment;
  YAML::Node p = YAML::Clone(experiment.driver->params);
  p["config"] = unit.scene->sim_config.string();
  p["closed_loop"] = true;
  p["route"] = "tour";
  p["start"] = unit.start;
  p["starts"] = settings.starts;
  p["tour_coverage"] = settings.tour_coverage;
  p["map_frame"] = "town";
  p["ground_truth"] = false;
  p["frames"] = 100000;
  e.driver->params = p;
  return e;
}

// What the car did over a drive, from the frames' DriveReports.
struct DriveTally {
  core::Path driven;  // every step; NaN between the pieces cut by an intervention
  std::vector<core::Intervention> events;
  std::vector<double> cross_track;
  std::shared_ptr<const core::Path> reference;
  double distance_m = 0.0;

  void add(const core::DriveReport& r) {
    if (!reference) reference = r.reference;
    for (const core::Pose2& p : r.driven) {
      const Eigen::Vector2d q = p.translation();
      if (!driven.empty() && std::isfinite(driven.points.back().x())) {
        const double step = (q - driven.points.back()).norm();
        if (step > 1.0) {  // the jump of an intervention
          driven.points.push_back(Eigen::Vector2d::Constant(std::nan("")));
        } else {
          distance_m += step;
        }
      }
      driven.points.push_back(q);
    }
    events.insert(events.end(), r.interventions.begin(), r.interventions.end());
    cross_track.push_back(r.cross_track_m);
  }
};

// The drive's planning cycles: compute time, late cycles, failures.
struct CycleTally {
  std::vector<double> ms;
  int late = 0, plan_failures = 0;
};

class DriveLoop {
 public:
  DriveLoop(const config::Experiment& experiment, const RunSetup& setup,
            const DriveSettings& settings, plugin::PluginHost& host, spdlog::logger& logger,
            std::shared_ptr<spdlog::logger> shared_logger)
      : experiment_(experiment),
        setup_(setup),
        settings_(settings),
        host_(host),
        logger_(logger),
        shared_logger_(std::move(shared_logger)) {}

  DriveRecord drive(const DriveUnit& unit) {
    DriveRecord rec = blankRecord(unit);
    const config::Experiment e = driveExperiment(experiment_, unit, settings_);
    auto driver = PluginSet::createDriver(e, host_, shared_logger_);
    if (!driver) return failed(std::move(rec), driver.status());
    DriveTally tally;
    CycleTally cycles;
    core::Status st = runCycles(*driver.value(), unit, &tally, &cycles, &rec);
    if (!st.isOk()) return failed(std::move(rec), st);
    finish(tally, cycles, &rec);
    return rec;
  }

 private:
  DriveRecord blankRecord(const DriveUnit& unit) const {
    DriveRecord rec;
    rec.pair = unit.pair;
    rec.field = setup_.pairs[unit.pair].first;
    rec.planner = setup_.pairs[unit.pair].second;
    rec.method = setup_.methodName(static_cast<std::size_t>(unit.pair));
    rec.scene = unit.scene->id;
    rec.start = unit.start;
    rec.realtime_factor = settings_.realtime_factor;
    for (const char* c : kInterventionCauses) rec.interventions[c] = 0;
    return rec;
  }

  static DriveRecord failed(DriveRecord rec, const core::Status& st) {
    rec.status = "failed";
    rec.end = "failed";
    rec.message = st.toString();
    return rec;
  }

  core::Status runCycles(plugin::Driver& driver, const DriveUnit& unit, DriveTally* tally,
                         CycleTally* cycles, DriveRecord* rec) {
    observe::Observer observer(setup_.observation);
    std::any planner_state;  // the method's PlanRequest::state, empty at the start of each drive
    FrameStream stream(driver, shared_logger_);
    rec->end = "time_limit";
    for (;;) {
      auto next = stream.next();
      if (!next) return next.status();
      const std::shared_ptr<core::Frame> frame = next.value();
      if (!frame) break;  // the driver's frame limit
      if (!frame->drive) return core::internalError("the sim driver gave no drive report");
      tally->add(*frame->drive);
      if (!rec->route.size() && frame->route) rec->route = *frame->route;
      rec->duration_s = frame->stamp_s;
      if (frame->drive->finished) {
        rec->end = "finished";
        break;
      }
      if (frame->stamp_s >= settings_.time_limit_s) break;
      ORFIELD_RETURN_IF_ERROR(planCycle(driver, unit, frame, observer, &planner_state, cycles));
    }
    return core::Status::ok();
  }

  // One cycle: observation, then the method step; the path goes back as a trajectory stamped
  // with the time it becomes available (the frame's stamp plus the cycle's compute time x the
  // realtime factor). A cycle without a path (any failure, empty_path) sends nothing: the car
  // keeps its previous plan (and stops at its end).
  core::Status planCycle(plugin::Driver& driver, const DriveUnit& unit,
                         const std::shared_ptr<core::Frame>& frame, observe::Observer& observer,
                         std::any* planner_state, CycleTally* cycles) {
    const auto& [field_id, planner_id] = setup_.pairs[unit.pair];
    const auto t0 = Clock::now();
    auto obs = observer.observe(frame);
    MethodOutcome outcome;
    if (obs) {
      const std::string where = unit.scene->id + " t=" + std::to_string(frame->stamp_s);
      const FrameFields fields =
          computeFields(setup_.plugins, fieldIdsOf(field_id), obs.value(), where, logger_);
      const MethodStep step{field_id, planner_id, setup_.settings.time_budget_ms,
                            experiment_.seed + static_cast<std::uint64_t>(frame->index),
                            planner_state};
      outcome = runMethod(setup_.plugins, step, obs.value(), fields);
      outcome.field = nullptr;  // `fields` ends here
    } else {
      outcome = failedBeforeMethod(StepStatus::kObserveFailed, obs.status());
    }
    const double ms = msSince(t0);
    cycles->ms.push_back(ms);
    if (ms * settings_.realtime_factor > settings_.cycle_budget_ms) ++cycles->late;
    if (!outcome.ok()) {
      ++cycles->plan_failures;
      return core::Status::ok();
    }
    return driver.command(trajectoryOf(outcome.result.path,
                                       frame->stamp_s + ms / 1000.0 * settings_.realtime_factor));
  }

  void finish(const DriveTally& tally, const CycleTally& cycles, DriveRecord* rec) const {
    rec->distance_m = tally.distance_m;
    rec->events = tally.events;
    for (const core::Intervention& i : tally.events) ++rec->interventions[i.cause];
    rec->cycles = static_cast<int>(cycles.ms.size());
    rec->late_cycles = cycles.late;
    rec->cycle_median_ms = median(cycles.ms, 0.0);
    rec->cycle_max_ms =
        cycles.ms.empty() ? 0.0 : *std::max_element(cycles.ms.begin(), cycles.ms.end());
    if (!tally.cross_track.empty()) {
      double sum = 0.0;
      for (double c : tally.cross_track) sum += c;
      rec->cross_track_mean_m = sum / static_cast<double>(tally.cross_track.size());
      rec->cross_track_max_m =
          *std::max_element(tally.cross_track.begin(), tally.cross_track.end());
    }
    if (cycles.plan_failures > 0)
      rec->message = std::to_string(cycles.plan_failures) + " cycles without a plan";
    if (tally.reference) rec->reference = *tally.reference;
    scoreCoverage(tally, rec);
    rec->driven = decimate(tally.driven, 0.5);
  }

  static void scoreCoverage(const DriveTally& tally, DriveRecord* rec) {
    auto kept = eval::deduplicateReference(rec->reference);
    auto curve = kept ? eval::coverageCurve(kept.value(), tally.driven) : kept.status();
    if (!curve || curve->size() != 31) {  // said in the record, never a silent 0
      rec->message += std::string(rec->message.empty() ? "" : "; ") + "coverage not computed: " +
                      (curve ? std::string("not 31 radii") : curve.status().toString());
      return;
    }
    rec->coverage_curve = curve.value();
    for (std::size_t k = 0; k < kDriveCoverageRadiiM.size(); ++k)
      rec->coverage[k] = curve->at(10 * k);
  }

  // A point every `step_m` of travel (NaN breaks kept).
  static core::Path decimate(const core::Path& p, double step_m) {
    core::Path out;
    for (const Eigen::Vector2d& q : p.points) {
      const bool brk = !std::isfinite(q.x());
      if (out.empty() || brk || !std::isfinite(out.points.back().x()) ||
          (q - out.points.back()).norm() >= step_m)
        out.points.push_back(q);
    }
    return out;
  }

  const config::Experiment& experiment_;
  const RunSetup& setup_;
  const DriveSettings& settings_;
  plugin::PluginHost& host_;
  spdlog::logger& logger_;
  std::shared_ptr<spdlog::logger> shared_logger_;
};

// Resumes the drives the folder's log already holds (a partial last line of a killed run dropped);
// refuses records of another method list.
core::Status resumeDrives(RecordLog<DriveRecord>& log, const RunSetup& setup,
                          spdlog::logger& logger) {
  const ReadDriveRecords& held = log.held();
  for (const DriveRecord& r : held.records) {
    if (r.pair < 0 || r.pair >= static_cast<int>(setup.pairs.size()) ||
        setup.methodName(static_cast<std::size_t>(r.pair)) != r.method) {
      return core::failedPrecondition((log.dir() / "drive.jsonl").string() +
                                      " holds drives of another config (method " + r.method +
                                      "); resume with the same config and --only, or use a new "
                                      "--out folder");
    }
  }
  const int dropped = held.dropped_lines;
  ORFIELD_RETURN_IF_ERROR(log.resume(held.records));
  if (log.unitsDone() > 0 || dropped > 0)
    logger.info("resuming {}: {} drives kept, {} partial lines dropped", log.dir().string(),
                log.unitsDone(), dropped);
  return core::Status::ok();
}

// The town's ground as the report's background (the same colours as the simulator's town.png).
core::Expected<SceneBackground> sceneBackground(const DriveScene& scene, long long seed) {
  auto cfg = sim::loadSimConfig(scene.sim_config);
  if (!cfg) return cfg.status();
  auto town = sim::buildTown(cfg->town, seed >= 0 ? static_cast<std::uint64_t>(seed) : cfg->seed);
  if (!town) return town.status();
  SceneBackground bg;
  bg.width = town->raster_w;
  bg.height = town->raster_h;
  bg.origin_m = town->raster_origin;
  bg.cell_m = town->params.ground_cell_m;
  bg.rgb.resize(static_cast<std::size_t>(bg.width) * bg.height * 3);
  for (std::size_t k = 0; k < town->ground_label.size(); ++k) {
    std::array<std::uint8_t, 3> c = {90, 140, 90};  // terrain
    const auto l = town->ground_label[k];
    if (l == sim::label::kRoad) c = {70, 70, 70};
    if (l == sim::label::kParking) c = {100, 100, 110};
    if (l == sim::label::kSidewalk) c = {170, 170, 170};
    if (town->occupied[k]) c = {160, 90, 60};
    std::copy(c.begin(), c.end(), bg.rgb.begin() + static_cast<long>(3 * k));
  }
  return bg;
}

core::Status writeReport(const fs::path& dir, const std::string& name, const Pairs& pairs,
                         const DriveSettings& settings, long long seed,
                         const std::vector<DriveRecord>& records) {
  DriveReportInfo info;
  info.name = name;
  for (const auto& [f, p] : pairs) info.methods.push_back(config::Experiment::methodName(f, p));
  info.realtime_mode = settings.realtime_factor == 0.0
                           ? "compute time ignored (realtime factor 0: every cycle one scan period)"
                           : "real time on this machine, measured compute time x " +
                                 std::to_string(settings.realtime_factor).substr(0, 4);
  info.time_limit_s = settings.time_limit_s;
  for (const DriveScene& s : settings.scenes) {
    auto bg = sceneBackground(s, seed);
    if (bg) info.backgrounds[s.id] = std::move(bg.value());
  }
  return writeDriveReport(dir, records, info);
}

long long driverSeed(const config::Experiment& e) {
  return e.driver && e.driver->params["seed"] ? e.driver->params["seed"].as<long long>() : -1;
}

core::Status runUnits(DriveLoop& loop, const DriveOptions& options,
                      const std::vector<DriveUnit>& units, RecordLog<DriveRecord>& log,
                      DriveSummary* summary, spdlog::logger& logger) {
  std::vector<const DriveUnit*> mine;
  for (std::size_t u = 0; u < units.size(); ++u) {
    if (options.shard.owns(static_cast<std::int64_t>(u))) mine.push_back(&units[u]);
  }
  Progress progress("drives", static_cast<std::int64_t>(mine.size()), options.progress);
  std::int64_t handled = 0, skipped = 0;
  for (const DriveUnit* unit : mine) {
    if (log.done(unit->key())) {
      ++summary->drives_resumed;
      progress.update(++handled, ++skipped);
      continue;
    }
    const DriveRecord rec = loop.drive(*unit);
    logger.info("drive {} {} start {}: {} ({}), {:.0f} m, {} interventions, coverage@3m {:.2f}",
                rec.method, rec.scene, rec.start, rec.end, rec.status, rec.distance_m,
                rec.interventionCount(), rec.coverage[1]);
    ORFIELD_RETURN_IF_ERROR(log.append({rec}));
    ++summary->drives_run;
    progress.update(++handled, skipped);
  }
  progress.finish();
  return core::Status::ok();
}

core::Status writeRunFiles(const config::Experiment& experiment, const RunSetup& setup,
                           const fs::path& dir) {
  return writeRecordsRunFiles(dir, experiment.name, config::effectiveConfigText(experiment),
                              setup.pairs,
                              "orfield drive: closed-loop records in drive.jsonl / drive.csv");
}

}  // namespace

core::Expected<DriveSummary> runDrive(const config::Experiment& experiment,
                                      plugin::PluginHost& host, const DriveOptions& options,
                                      const std::shared_ptr<spdlog::logger>& logger) {
  auto settings = driveSettingsOf(experiment, options);
  if (!settings) return settings.status();
  // Online: the route is localised from the past only, and each drive starts at its route's start
  // (a closed tour passes its start again later).
  auto setup =
      RunSetup::create(experiment, host, options.only, logger, [](observe::ObserverParams* p) {
        p->route_alignment = observe::RouteAlignment::kCausal;
        p->route.first_match_at_start = true;
        return core::Status::ok();
      });
  if (!setup) return setup.status();
  auto units = listUnits(setup.value(), settings.value(), options, settings->starts);
  if (!units) return units.status();
  auto log = RecordLog<DriveRecord>::open(options.out_dir, driveRowFormat());
  if (!log) return log.status();
  ORFIELD_RETURN_IF_ERROR(resumeDrives(log.value(), setup.value(), *logger));
  ORFIELD_RETURN_IF_ERROR(writeRunFiles(experiment, setup.value(), options.out_dir));

  DriveSummary summary;
  DriveLoop loop(experiment, setup.value(), settings.value(), host, *logger, logger);
  ORFIELD_RETURN_IF_ERROR(runUnits(loop, options, units.value(), log.value(), &summary, *logger));
  auto all = log->finish();
  if (!all) return all.status();
  summary.records = static_cast<int>(all->records.size());
  for (const DriveRecord& r : all->records) summary.drives_failed += r.status == "failed" ? 1 : 0;
  if (options.report) {
    ORFIELD_RETURN_IF_ERROR(writeReport(options.out_dir, experiment.name, setup->pairs,
                                        settings.value(), driverSeed(experiment), all->records));
  }
  return summary;
}

core::Status writeMergedDriveReport(const fs::path& out_dir, const fs::path& config,
                                    const std::string& name, const Pairs& pairs,
                                    const std::vector<DriveRecord>& records) {
  auto loaded = config::loadYamlFile(config);
  if (!loaded) return loaded.status();
  try {
    const YAML::Node& root = loaded.value();
    auto settings = DriveSettings::fromYaml(root["drive"], config.parent_path());
    if (!settings) return settings.status().withContext(config.string());
    const long long seed = root["driver"]["seed"] ? root["driver"]["seed"].as<long long>() : -1;
    return writeReport(out_dir, name, pairs, settings.value(), seed, records);
  } catch (const YAML::Exception& e) {
    return core::parseError(config.string() + ": " + e.what());
  }
}

}  // namespace orfield::pipeline
