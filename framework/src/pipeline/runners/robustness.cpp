#include "orfield/pipeline/runners/robustness.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <sstream>

#include <spdlog/fmt/fmt.h>

#include "orfield/io/atomic_file.hpp"
#include "orfield/observe/observer.hpp"
#include "orfield/observe/picture.hpp"
#include "orfield/pipeline/reports/method_style.hpp"
#include "orfield/pipeline/stages/frame_stages.hpp"
#include "orfield/pipeline/stages/frame_stream.hpp"
#include "orfield/pipeline/stages/method_step.hpp"
#include "orfield/pipeline/stages/run_setup.hpp"
#include "orfield/plugin/planner.hpp"

#include "../records/csv_text.hpp"
#include "../records/numbers.hpp"

namespace fs = std::filesystem;

namespace orfield::pipeline {
namespace {

observe::Rgb colourOf(std::size_t method) { return methodColour(method); }

// One (angle, method) outcome.
struct Row {
  double angle_deg = 0.0;
  std::size_t method = 0;
  std::string status;  // the method step's row status (MethodOutcome::rowStatus)
  InsideCount count;
  core::Path path;  // ego frame
  bool ok() const { return count.points > 0; }
};

// The frame's BEV with free space tinted green.
observe::RgbImage background(const core::Observation& obs) {
  observe::RgbImage img = observe::bevPicture(obs.bev);
  if (obs.free_space) {
    for (std::size_t k = 0; k < obs.free_space->size(); ++k) {
      if (obs.free_space->data()[k]) {
        img.rgb[3 * k + 1] = std::max<std::uint8_t>(img.rgb[3 * k + 1], 70);
      }
    }
  }
  return img;
}

}  // namespace

core::Path rotateRouteAbout(const core::Path& route_map, const Eigen::Vector2d& centre,
                            double angle_rad) {
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  Eigen::Matrix2d r;
  r << c, -s, s, c;
  core::Path out;
  out.points.reserve(route_map.size());
  for (const Eigen::Vector2d& p : route_map.points) out.points.push_back(centre + r * (p - centre));
  return out;
}

InsideCount countInsideFreeSpace(const core::Path& path, const core::Grid<std::uint8_t>& free_space,
                                 double step_m) {
  InsideCount n;
  if (path.empty()) return n;
  const core::Path points = path.size() >= 2 ? core::resampleByArcLength(path, step_m) : path;
  for (const Eigen::Vector2d& p : points.points) {
    ++n.points;
    const core::CellIndex cell = free_space.geometry().cellOf(p);
    if (free_space.contains(cell) && free_space.at(cell) != 0) ++n.inside;
  }
  return n;
}

namespace {

// The observation settings of the analysis: it needs free space; each rotated route is localised
// afresh (causal, any heading).
RunSetup::AdjustObservation rotationObservation(const config::Experiment& experiment,
                                                spdlog::logger& logger) {
  return [&experiment, &logger](observe::ObserverParams* params) -> core::Status {
    if (params->free_space == observe::FreeSpaceSource::kNone) {
      return core::failedPrecondition(
          experiment.file.string() +
          ": the robustness analysis counts planned points in free space, but "
          "observation.free_space is none: set observation.free_space: labels (labelled scans) "
          "or geometric");
    }
    if (params->route_alignment == observe::RouteAlignment::kDtw) {
      params->route_alignment = observe::RouteAlignment::kCausal;
      logger.info(
          "robustness: observation.route_alignment dtw overridden to causal (each rotated route "
          "is localised afresh)");
    }
    // A rotated route points away from the ego heading; the causal localiser's heading gate
    // would reject it beyond 90 deg, so the analysis matches the nearest route point whatever
    // its direction.
    params->route.heading_gate_deg = 180.0;
    return core::Status::ok();
  };
}

// The analysed frame and the frames before it the driver could not read.
struct Target {
  std::shared_ptr<core::Frame> frame;        // null when the analysed frame itself is unreadable
  std::vector<FrameReadFailure> unreadable;  // up to and including the analysed index
};

// Streams up to the analysed frame through FrameStream; the frames before it go into the scan
// history (without their route: the localiser of each rotation starts afresh on the rotated
// route). A frame the driver could not read is left out of the history and recorded; the
// analysed frame unreadable gives a Target without a frame (read_failed rows).
core::Expected<Target> streamToFrame(plugin::Driver& driver, std::int64_t index,
                                     observe::Observer* history,
                                     const std::shared_ptr<spdlog::logger>& logger) {
  FrameStream stream(driver, logger);
  Target out;
  std::int64_t last_index = -1;
  for (;;) {
    auto next = stream.next();
    for (FrameReadFailure& f : stream.takeReadFailures()) {
      last_index = f.index;
      if (f.index <= index) out.unreadable.push_back(std::move(f));
    }
    if (!next) return next.status().withContext("robustness");
    std::shared_ptr<core::Frame> frame = next.value();
    if (!frame) break;
    last_index = frame->index;
    if (frame->index == index) {
      if (!frame->route || frame->route->size() < 2) {
        return core::failedPrecondition("frame " + std::to_string(index) +
                                        ": the driver gives no OSM route to rotate");
      }
      out.frame = std::move(frame);
      return out;
    }
    if (frame->index > index) break;
    frame->route.reset();
    frame->ground_truth.reset();
    history->remember(std::move(frame));
  }
  if (!out.unreadable.empty() && out.unreadable.back().index == index) return out;
  return core::Status(core::StatusCode::kOutOfRange,
                      "--frame " + std::to_string(index) +
                          ": the sequence has no such frame (last index " +
                          std::to_string(last_index) + ")");
}

struct Rotations {
  std::vector<Row> rows;                       // angle-major, method order inside an angle
  std::optional<core::Observation> reference;  // the unrotated observation, for the pictures
};

// Every method on one rotated observation: its method step, each case without planner history.
void planOneRotation(const config::Experiment& experiment, const RunSetup& setup,
                     const core::Observation& obs, double angle_deg, int k, spdlog::logger& logger,
                     std::vector<Row>* rows) {
  const std::string where = "robustness: " + fmt::format("{}", angle_deg) + " deg";
  const FrameFields fields = computeFields(setup.plugins, setup.field_ids, obs, where, logger);
  PairStates states;  // every case starts without history: one slot per pair, empty
  for (std::size_t m = 0; m < setup.pairs.size(); ++m) {
    const auto& [field, planner] = setup.pairs[m];
    const MethodStep step{field, planner, setup.settings.time_budget_ms,
                          experiment.seed + static_cast<std::uint64_t>(k),
                          states.of(field, planner)};
    MethodOutcome outcome = runMethod(setup.plugins, step, obs, fields);
    Row row{angle_deg, m, outcome.rowStatus(), {}, {}};
    if (outcome.status == StepStatus::kPlanFailed) {
      logger.warn("{}: {}: {}", where, setup.methodName(m), outcome.error.toString());
    } else if (outcome.ok()) {
      row.count = countInsideFreeSpace(outcome.result.path, *obs.free_space);
      row.path = std::move(outcome.result.path);
    }
    rows->push_back(std::move(row));
  }
}

// The rows of a case that never reached its methods (read_failed, observe_failed).
void failedRotation(const RunSetup& setup, double angle_deg, const MethodOutcome& failed,
                    std::vector<Row>* rows) {
  for (std::size_t m = 0; m < setup.pairs.size(); ++m)
    rows->push_back({angle_deg, m, failed.rowStatus(), {}, {}});
}

// Every rotation's rows; the analysed frame unreadable: read_failed rows for every case.
core::Expected<Rotations> planRotations(const config::Experiment& experiment, const RunSetup& setup,
                                        const observe::Observer& history, const Target& read,
                                        int angles, double step_deg, spdlog::logger& logger) {
  Rotations out;
  if (!read.frame) {
    const MethodOutcome failed =
        failedBeforeMethod(StepStatus::kReadFailed, read.unreadable.back().status);
    for (int k = 0; k < angles; ++k) failedRotation(setup, k * step_deg, failed, &out.rows);
    return out;
  }
  const core::Frame& target = *read.frame;
  const core::Pose2 ego = core::toPose2(target.pose);
  for (int k = 0; k < angles; ++k) {
    const double angle_deg = k * step_deg;
    auto frame = std::make_shared<core::Frame>(target);
    frame->route = std::make_shared<const core::Path>(
        rotateRouteAbout(*target.route, ego.translation(), angle_deg * M_PI / 180.0));
    observe::Observer observer = history;  // the scan history, a fresh localiser
    auto obs = observer.observe(frame);
    if (obs && !obs->free_space) {
      return core::failedPrecondition(
          "frame " + std::to_string(target.index) +
          ": the observation has no free space (observation.free_space: labels needs labelled "
          "scans, geometric needs points)");
    }
    if (!obs) {
      logger.warn("robustness: {} deg: {}", angle_deg, obs.status().toString());
      failedRotation(setup, angle_deg, failedBeforeMethod(StepStatus::kObserveFailed, obs.status()),
                     &out.rows);
      continue;
    }
    if (k == 0) out.reference = obs.value();
    planOneRotation(experiment, setup, obs.value(), angle_deg, k, logger, &out.rows);
  }
  return out;
}

std::vector<RobustnessMethodResult> perMethod(const RunSetup& setup, const std::vector<Row>& rows) {
  const std::size_t n = setup.pairs.size();
  std::vector<RobustnessMethodResult> results(n);
  std::vector<long long> points(n, 0), inside(n, 0);
  for (std::size_t m = 0; m < n; ++m) {
    results[m].field = setup.pairs[m].first;
    results[m].planner = setup.pairs[m].second;
    results[m].method = setup.methodName(m);
  }
  for (const Row& r : rows) {
    RobustnessMethodResult& res = results[r.method];
    if (!r.ok()) {
      ++res.failed;
      continue;
    }
    ++res.plans;
    res.inside_share += static_cast<double>(r.count.inside) / r.count.points;
    points[r.method] += r.count.points;
    inside[r.method] += r.count.inside;
  }
  for (std::size_t m = 0; m < n; ++m) {
    if (results[m].plans > 0) results[m].inside_share /= results[m].plans;
    if (points[m] > 0) results[m].pooled_share = static_cast<double>(inside[m]) / points[m];
  }
  return results;
}

core::Status writeRobustnessCsv(const fs::path& dir, const std::vector<Row>& rows,
                                const std::vector<RobustnessMethodResult>& results) {
  std::string csv = "angle_deg,method,status,points,inside,share\n";
  for (const Row& r : rows) {
    const double share = static_cast<double>(r.count.inside) / r.count.points;
    csv += csvNumber(r.angle_deg, 1) + "," + csvField(results[r.method].method) + "," +
           csvField(r.status) + "," + std::to_string(r.count.points) + "," +
           std::to_string(r.count.inside) + "," + (r.ok() ? csvNumber(share, 4) : "") + "\n";
  }
  return io::writeFileAtomic(dir / "robustness.csv", csv);
}

// Every method's paths over the BEV (robustness.png), and one picture per method.
core::Status writeRobustnessPictures(const fs::path& dir, const Rotations& rotations,
                                     const core::Frame& target,
                                     const std::vector<RobustnessMethodResult>& results) {
  if (!rotations.reference) return core::Status::ok();
  const core::Observation& reference = *rotations.reference;
  const core::Pose2 to_ego = core::toPose2(target.pose).inverse();
  core::Path route_ego;
  for (const Eigen::Vector2d& p : target.route->points)
    route_ego.points.push_back(to_ego.transform(p));
  observe::RgbImage all = background(reference);
  std::vector<observe::RgbImage> per(results.size(), all);
  for (const Row& r : rotations.rows) {
    if (!r.ok()) continue;
    observe::drawPath(&all, reference.geometry, r.path, colourOf(r.method), 1);
    observe::drawPath(&per[r.method], reference.geometry, r.path, colourOf(r.method), 1);
  }
  // The original route last, over the paths.
  observe::drawPath(&all, reference.geometry, route_ego, {255, 255, 255}, 2);
  for (observe::RgbImage& img : per) {
    observe::drawPath(&img, reference.geometry, route_ego, {255, 255, 255}, 2);
  }
  ORFIELD_RETURN_IF_ERROR(observe::writePng(dir / "robustness.png", all));
  for (std::size_t m = 0; m < results.size(); ++m) {
    ORFIELD_RETURN_IF_ERROR(
        observe::writePng(dir / ("robustness_" + fileSafe(results[m].method) + ".png"), per[m]));
  }
  return core::Status::ok();
}

// The frames the driver could not read, said in the report: the analysed one (every row
// read_failed) or earlier ones (missing from the scan history).
std::string unreadableNote(const Target& read, std::int64_t frame) {
  std::string note;
  for (const FrameReadFailure& f : read.unreadable) {
    note += "Frame " + std::to_string(f.index) + " could not be read (" + f.status.toString() +
            (f.index == frame ? "): every row is read_failed.\n\n"
                              : "): its scan is missing from the scan history.\n\n");
  }
  return note;
}

core::Status writeRobustnessReport(const fs::path& dir, const config::Experiment& experiment,
                                   const Target& read, const RobustnessOptions& options, int angles,
                                   const std::vector<RobustnessMethodResult>& results) {
  const std::string sequence = read.frame ? read.frame->sequence : read.unreadable.back().sequence;
  std::ostringstream md;
  md << "# Robustness analysis: " << experiment.name << "\n\n"
     << unreadableNote(read, options.frame) << "Sequence " << sequence << ", frame "
     << options.frame << ": the whole OSM route "
     << "rotated about the ego from 0 to 360 deg in steps of " << fixedDigits(options.step_deg, 1)
     << " deg (" << angles << " rotations). Each method plans on every rotated route; its "
     << "path, resampled every 0.5 m, is checked against the observation's free space (points "
     << "outside the grid count as outside).\n\n"
     << "| method | colour (RGB) | mean inside share | pooled share | plans | failed | picture "
        "|\n|---|---|---|---|---|---|---|\n";
  for (std::size_t m = 0; m < results.size(); ++m) {
    const RobustnessMethodResult& r = results[m];
    const observe::Rgb c = colourOf(m);
    md << "| " << r.method << " | " << int(c[0]) << ", " << int(c[1]) << ", " << int(c[2]) << " | "
       << (r.plans > 0 ? fixedDigits(100.0 * r.inside_share, 1) + " %" : "-") << " | "
       << (r.plans > 0 ? fixedDigits(100.0 * r.pooled_share, 1) + " %" : "-") << " | " << r.plans
       << " | " << r.failed << " | robustness_" << fileSafe(r.method) << ".png |\n";
  }
  md << "\nMean inside share: the mean over the rotations that gave a path of the share of its "
        "points in free space; pooled share: all inside points over all points. Failed: the "
        "field or planner returned an error, or no path.\n\nrobustness.png: the frame's BEV, "
        "free space tinted green, the original route in white, every method's paths in its "
        "colour. Rows per rotation and method: robustness.csv.\n";
  return io::writeFileAtomic(dir / "robustness.md", md.str());
}

core::Status checkOptions(const RobustnessOptions& options) {
  if (!(options.step_deg > 0.0 && options.step_deg <= 180.0)) {
    return core::invalidArgument("--step-deg = " + fixedDigits(options.step_deg, 3) +
                                 ": must be in (0, 180]");
  }
  if (options.frame < 0) {
    return core::invalidArgument("--frame = " + std::to_string(options.frame) + ": must be >= 0");
  }
  if (options.out_dir.empty()) return core::invalidArgument("robustness: no output folder");
  return core::Status::ok();
}

}  // namespace

core::Expected<std::vector<RobustnessMethodResult>> runRobustness(
    const config::Experiment& experiment, plugin::PluginHost& host,
    const RobustnessOptions& options, const std::shared_ptr<spdlog::logger>& logger) {
  ORFIELD_RETURN_IF_ERROR(checkOptions(options));
  auto setup = RunSetup::create(experiment, host, options.only, logger,
                                rotationObservation(experiment, *logger));
  if (!setup) return setup.status();
  auto driver = PluginSet::createDriver(experiment, host, logger);
  if (!driver) return driver.status();
  observe::Observer history(setup->observation);
  auto target = streamToFrame(*driver.value(), options.frame, &history, logger);
  if (!target) return target.status();

  std::error_code ec;
  fs::create_directories(options.out_dir, ec);
  if (ec) return core::ioError(options.out_dir.string() + ": cannot create: " + ec.message());
  const int angles = static_cast<int>(std::ceil(360.0 / options.step_deg - 1e-9));
  auto rotations = planRotations(experiment, setup.value(), history, target.value(), angles,
                                 options.step_deg, *logger);
  if (!rotations) return rotations.status();
  std::vector<RobustnessMethodResult> results = perMethod(setup.value(), rotations->rows);
  ORFIELD_RETURN_IF_ERROR(writeRobustnessCsv(options.out_dir, rotations->rows, results));
  if (target->frame) {
    ORFIELD_RETURN_IF_ERROR(
        writeRobustnessPictures(options.out_dir, rotations.value(), *target->frame, results));
  }
  ORFIELD_RETURN_IF_ERROR(
      writeRobustnessReport(options.out_dir, experiment, target.value(), options, angles, results));
  return results;
}

}  // namespace orfield::pipeline
