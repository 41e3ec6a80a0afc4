#include "orfield/pipeline/robustness.hpp"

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
#include "orfield/pipeline/frame_stages.hpp"
#include "orfield/pipeline/run_setup.hpp"
#include "orfield/pipeline/run_viz.hpp"
#include "orfield/plugin/planner.hpp"

namespace fs = std::filesystem;

namespace orfield::pipeline {
namespace {

observe::Rgb colourOf(std::size_t method) { return methodColour(method); }

// One (angle, method) outcome.
struct Row {
  double angle_deg = 0.0;
  std::size_t method = 0;
  std::string status;  // plan status name, or field_failed / failed / empty_path / observe_failed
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

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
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

// Streams up to the analysed frame; the frames before it go into the scan history (without their
// route: the localiser of each rotation starts afresh on the rotated route).
core::Expected<std::shared_ptr<core::Frame>> streamToFrame(plugin::Driver& driver,
                                                           std::int64_t index,
                                                           observe::Observer* history) {
  std::int64_t last_index = -1;
  for (;;) {
    auto frame = std::make_shared<core::Frame>();
    const core::Status st = driver.next(frame.get());
    if (st.code() == core::StatusCode::kEndOfData) break;
    if (!st.isOk()) return st.withContext("robustness: driver");
    last_index = frame->index;
    if (frame->index == index) {
      if (!frame->route || frame->route->size() < 2) {
        return core::failedPrecondition("frame " + std::to_string(index) +
                                        ": the driver gives no OSM route to rotate");
      }
      return frame;
    }
    if (frame->index > index) break;
    frame->route.reset();
    frame->ground_truth.reset();
    history->remember(std::move(frame));
  }
  return core::Status(core::StatusCode::kOutOfRange,
                      "--frame " + std::to_string(index) +
                          ": the sequence has no such frame (last index " +
                          std::to_string(last_index) + ")");
}

struct Rotations {
  std::vector<Row> rows;                       // angle-major, method order inside an angle
  std::optional<core::Observation> reference;  // the unrotated observation, for the pictures
};

// Every method on one rotated observation.
void planOneRotation(const config::Experiment& experiment, const RunSetup& setup,
                     const core::Observation& obs, double angle_deg, int k, spdlog::logger& logger,
                     std::vector<Row>* rows) {
  const std::string where = "robustness: " + fmt::format("{}", angle_deg) + " deg";
  const FrameFields fields = computeFields(setup.plugins, setup.field_ids, obs, where, logger);
  PairStates states;  // every case starts without history: one slot per pair, empty
  for (std::size_t m = 0; m < setup.pairs.size(); ++m) {
    Row row{angle_deg, m, "", {}, {}};
    const FieldResult* fr = fieldOf(fields, setup.pairs[m].first);
    if (fr && !fr->status.isOk()) {
      row.status = "field_failed";
      rows->push_back(std::move(row));
      continue;
    }
    PlanOutcome plan =
        planOn(*setup.plugins.planner(setup.pairs[m].second), obs, fr ? &fr->field : nullptr,
               setup.settings.time_budget_ms, experiment.seed + static_cast<std::uint64_t>(k),
               states.of(setup.pairs[m].first, setup.pairs[m].second));
    if (!plan.status.isOk()) {
      logger.warn("{}: {}: {}", where, setup.methodName(m), plan.status.toString());
      row.status = "failed";
    } else if (plan.result.path.empty()) {
      row.status = "empty_path";
    } else {
      row.status = std::string(plugin::planStatusName(plan.result.debug.status));
      row.count = countInsideFreeSpace(plan.result.path, *obs.free_space);
      row.path = std::move(plan.result.path);
    }
    rows->push_back(std::move(row));
  }
}

core::Expected<Rotations> planRotations(const config::Experiment& experiment, const RunSetup& setup,
                                        const observe::Observer& history, const core::Frame& target,
                                        int angles, double step_deg, spdlog::logger& logger) {
  const core::Pose2 ego = core::toPose2(target.pose);
  Rotations out;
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
      for (std::size_t m = 0; m < setup.pairs.size(); ++m)
        out.rows.push_back({angle_deg, m, "observe_failed", {}, {}});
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
    csv += fixed(r.angle_deg, 1) + "," + results[r.method].method + "," + r.status + "," +
           std::to_string(r.count.points) + "," + std::to_string(r.count.inside) + "," +
           (r.ok() ? fixed(static_cast<double>(r.count.inside) / r.count.points, 4) : "") + "\n";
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

core::Status writeRobustnessReport(const fs::path& dir, const config::Experiment& experiment,
                                   const core::Frame& target, const RobustnessOptions& options,
                                   int angles, const std::vector<RobustnessMethodResult>& results) {
  std::ostringstream md;
  md << "# Robustness analysis: " << experiment.name << "\n\n"
     << "Sequence " << target.sequence << ", frame " << options.frame << ": the whole OSM route "
     << "rotated about the ego from 0 to 360 deg in steps of " << fixed(options.step_deg, 1)
     << " deg (" << angles << " rotations). Each method plans on every rotated route; its "
     << "path, resampled every 0.5 m, is checked against the observation's free space (points "
     << "outside the grid count as outside).\n\n"
     << "| method | colour (RGB) | mean inside share | pooled share | plans | failed | picture "
        "|\n|---|---|---|---|---|---|---|\n";
  for (std::size_t m = 0; m < results.size(); ++m) {
    const RobustnessMethodResult& r = results[m];
    const observe::Rgb c = colourOf(m);
    md << "| " << r.method << " | " << int(c[0]) << ", " << int(c[1]) << ", " << int(c[2]) << " | "
       << (r.plans > 0 ? fixed(100.0 * r.inside_share, 1) + " %" : "-") << " | "
       << (r.plans > 0 ? fixed(100.0 * r.pooled_share, 1) + " %" : "-") << " | " << r.plans << " | "
       << r.failed << " | robustness_" << fileSafe(r.method) << ".png |\n";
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
    return core::invalidArgument("--step-deg = " + fixed(options.step_deg, 3) +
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
  auto target = streamToFrame(*driver.value(), options.frame, &history);
  if (!target) return target.status();

  std::error_code ec;
  fs::create_directories(options.out_dir, ec);
  if (ec) return core::ioError(options.out_dir.string() + ": cannot create: " + ec.message());
  const int angles = static_cast<int>(std::ceil(360.0 / options.step_deg - 1e-9));
  auto rotations = planRotations(experiment, setup.value(), history, *target.value(), angles,
                                 options.step_deg, *logger);
  if (!rotations) return rotations.status();
  std::vector<RobustnessMethodResult> results = perMethod(setup.value(), rotations->rows);
  ORFIELD_RETURN_IF_ERROR(writeRobustnessCsv(options.out_dir, rotations->rows, results));
  ORFIELD_RETURN_IF_ERROR(
      writeRobustnessPictures(options.out_dir, rotations.value(), *target.value(), results));
  ORFIELD_RETURN_IF_ERROR(writeRobustnessReport(options.out_dir, experiment, *target.value(),
                                                options, angles, results));
  return results;
}

}  // namespace orfield::pipeline
