#include "orfield/pipeline/robustness.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <sstream>

#include "orfield/io/atomic_file.hpp"
#include "orfield/observe/observer.hpp"
#include "orfield/observe/picture.hpp"
#include "orfield/pipeline/ablation.hpp"
#include "orfield/pipeline/evaluation_settings.hpp"
#include "orfield/pipeline/plugin_set.hpp"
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

core::Expected<std::vector<RobustnessMethodResult>> runRobustness(
    const config::Experiment& experiment, plugin::PluginHost& host,
    const RobustnessOptions& options, const std::shared_ptr<spdlog::logger>& logger) {
  if (!(options.step_deg > 0.0 && options.step_deg <= 180.0)) {
    return core::invalidArgument("--step-deg = " + fixed(options.step_deg, 3) +
                                 ": must be in (0, 180]");
  }
  if (options.frame < 0) {
    return core::invalidArgument("--frame = " + std::to_string(options.frame) + ": must be >= 0");
  }
  if (options.out_dir.empty()) return core::invalidArgument("robustness: no output folder");
  auto settings = EvaluationSettings::fromYaml(experiment.evaluation);
  if (!settings) return settings.status().withContext(experiment.file.string());
  auto params_or = observe::ObserverParams::fromYaml(experiment.observation);
  if (!params_or) return params_or.status().withContext(experiment.file.string());
  observe::ObserverParams params = params_or.value();
  if (params.free_space == observe::FreeSpaceSource::kNone) {
    return core::failedPrecondition(
        experiment.file.string() +
        ": the robustness analysis counts planned points in free space, but "
        "observation.free_space is none: set observation.free_space: labels (labelled scans) or "
        "geometric");
  }
  if (params.route_alignment == observe::RouteAlignment::kDtw) {
    params.route_alignment = observe::RouteAlignment::kCausal;
    logger->info(
        "robustness: observation.route_alignment dtw overridden to causal (each rotated route is "
        "localised afresh)");
  }
  // A rotated route points away from the ego heading; the causal localiser's heading gate would
  // reject it beyond 90 deg, so the analysis matches the nearest route point whatever its
  // direction.
  params.route.heading_gate_deg = 180.0;

  auto pairs_or = selectPairs(experiment, options.only);
  if (!pairs_or) return pairs_or.status();
  const auto pairs = pairs_or.value();
  auto plugins = PluginSet::create(experiment, host, pairs, logger);
  if (!plugins) return plugins.status();
  const std::vector<std::string> field_ids = usedFieldIds(pairs);

  // Stream up to the frame; the frames before it go into the scan history (without their route:
  // the localiser of each rotation starts afresh on the rotated route).
  auto driver_or = PluginSet::createDriver(experiment, host, logger);
  if (!driver_or) return driver_or.status();
  plugin::Driver& driver = *driver_or.value();
  observe::Observer base(params);
  std::shared_ptr<core::Frame> target;
  std::int64_t last_index = -1;
  for (;;) {
    auto frame = std::make_shared<core::Frame>();
    const core::Status st = driver.next(frame.get());
    if (st.code() == core::StatusCode::kEndOfData) break;
    if (!st.isOk()) return st.withContext("robustness: driver");
    last_index = frame->index;
    if (frame->index == options.frame) {
      target = std::move(frame);
      break;
    }
    if (frame->index > options.frame) break;
    frame->route.reset();
    frame->ground_truth.reset();
    base.remember(std::move(frame));
  }
  if (!target) {
    return core::Status(core::StatusCode::kOutOfRange,
                        "--frame " + std::to_string(options.frame) +
                            ": the sequence has no such frame (last index " +
                            std::to_string(last_index) + ")");
  }
  if (!target->route || target->route->size() < 2) {
    return core::failedPrecondition("frame " + std::to_string(options.frame) +
                                    ": the driver gives no OSM route to rotate");
  }
  const core::Pose2 ego = core::toPose2(target->pose);
  const std::shared_ptr<const core::Path> route = target->route;

  std::error_code ec;
  fs::create_directories(options.out_dir, ec);
  if (ec) return core::ioError(options.out_dir.string() + ": cannot create: " + ec.message());

  const int angles = static_cast<int>(std::ceil(360.0 / options.step_deg - 1e-9));
  std::vector<Row> rows;
  std::optional<core::Observation> reference;  // the unrotated observation, for the pictures
  for (int k = 0; k < angles; ++k) {
    const double angle_deg = k * options.step_deg;
    auto frame = std::make_shared<core::Frame>(*target);
    frame->route = std::make_shared<const core::Path>(
        rotateRouteAbout(*route, ego.translation(), angle_deg * M_PI / 180.0));
    observe::Observer observer = base;  // the scan history, a fresh localiser
    auto obs_or = observer.observe(frame);
    if (obs_or && !obs_or->free_space) {
      return core::failedPrecondition(
          "frame " + std::to_string(options.frame) +
          ": the observation has no free space (observation.free_space: labels needs labelled "
          "scans, geometric needs points)");
    }
    if (!obs_or) {
      logger->warn("robustness: {} deg: {}", angle_deg, obs_or.status().toString());
      for (std::size_t m = 0; m < pairs.size(); ++m)
        rows.push_back({angle_deg, m, "observe_failed", {}, {}});
      continue;
    }
    const core::Observation& obs = obs_or.value();
    if (k == 0) reference = obs;
    std::map<std::string, core::OrField> fields;
    std::map<std::string, core::Status> field_status;
    for (const std::string& id : field_ids) {
      core::OrField field;
      core::Status st = plugins->field(id)->compute(obs, &field);
      if (!st.isOk())
        logger->warn("robustness: {} deg: field {}: {}", angle_deg, id, st.toString());
      else
        fields.emplace(id, std::move(field));
      field_status.emplace(id, std::move(st));
    }
    for (std::size_t m = 0; m < pairs.size(); ++m) {
      const auto& [field_id, planner_id] = pairs[m];
      Row row{angle_deg, m, "", {}, {}};
      if (field_id != "none" && !field_status.at(field_id).isOk()) {
        row.status = "field_failed";
        rows.push_back(std::move(row));
        continue;
      }
      plugin::PlanRequest request;
      request.observation = &obs;
      request.field = field_id == "none" ? nullptr : &fields.at(field_id);
      request.time_budget_ms = settings->time_budget_ms;
      request.seed = experiment.seed + static_cast<std::uint64_t>(k);
      plugin::PlanResult result;
      const core::Status ps = plugins->planner(planner_id)->plan(request, &result);
      if (!ps.isOk()) {
        logger->warn("robustness: {} deg: {}: {}", angle_deg,
                     config::Experiment::methodName(field_id, planner_id), ps.toString());
        row.status = "failed";
      } else if (result.path.empty()) {
        row.status = "empty_path";
      } else {
        row.status = std::string(plugin::planStatusName(result.debug.status));
        row.count = countInsideFreeSpace(result.path, *obs.free_space);
        row.path = std::move(result.path);
      }
      rows.push_back(std::move(row));
    }
  }

  // Per method.
  std::vector<RobustnessMethodResult> results(pairs.size());
  std::vector<long long> points(pairs.size(), 0), inside(pairs.size(), 0);
  for (std::size_t m = 0; m < pairs.size(); ++m) {
    results[m].field = pairs[m].first;
    results[m].planner = pairs[m].second;
    results[m].method = config::Experiment::methodName(pairs[m].first, pairs[m].second);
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
  for (std::size_t m = 0; m < pairs.size(); ++m) {
    if (results[m].plans > 0) results[m].inside_share /= results[m].plans;
    if (points[m] > 0) results[m].pooled_share = static_cast<double>(inside[m]) / points[m];
  }

  // robustness.csv
  std::string csv = "angle_deg,method,status,points,inside,share\n";
  for (const Row& r : rows) {
    csv += fixed(r.angle_deg, 1) + "," + results[r.method].method + "," + r.status + "," +
           std::to_string(r.count.points) + "," + std::to_string(r.count.inside) + "," +
           (r.ok() ? fixed(static_cast<double>(r.count.inside) / r.count.points, 4) : "") + "\n";
  }
  ORFIELD_RETURN_IF_ERROR(io::writeFileAtomic(options.out_dir / "robustness.csv", csv));

  // Pictures: every method's paths over the BEV, and one picture per method.
  const core::Pose2 to_ego = ego.inverse();
  core::Path route_ego;
  for (const Eigen::Vector2d& p : route->points) route_ego.points.push_back(to_ego.transform(p));
  if (reference) {
    observe::RgbImage all = background(*reference);
    std::vector<observe::RgbImage> per(pairs.size(), all);
    for (const Row& r : rows) {
      if (!r.ok()) continue;
      observe::drawPath(&all, reference->geometry, r.path, colourOf(r.method), 1);
      observe::drawPath(&per[r.method], reference->geometry, r.path, colourOf(r.method), 1);
    }
    // The original route last, over the paths.
    observe::drawPath(&all, reference->geometry, route_ego, {255, 255, 255}, 2);
    for (observe::RgbImage& img : per) {
      observe::drawPath(&img, reference->geometry, route_ego, {255, 255, 255}, 2);
    }
    ORFIELD_RETURN_IF_ERROR(observe::writePng(options.out_dir / "robustness.png", all));
    for (std::size_t m = 0; m < pairs.size(); ++m) {
      ORFIELD_RETURN_IF_ERROR(observe::writePng(
          options.out_dir / ("robustness_" + fileSafe(results[m].method) + ".png"), per[m]));
    }
  }

  // robustness.md
  std::ostringstream md;
  md << "# Robustness analysis: " << experiment.name << "\n\n"
     << "Sequence " << target->sequence << ", frame " << options.frame << ": the whole OSM route "
     << "rotated about the ego from 0 to 360 deg in steps of " << fixed(options.step_deg, 1)
     << " deg (" << angles << " rotations). Each method plans on every rotated route; its "
     << "path, resampled every 0.5 m, is checked against the observation's free space (points "
     << "outside the grid count as outside).\n\n"
     << "| method | colour (RGB) | mean inside share | pooled share | plans | failed | picture "
        "|\n|---|---|---|---|---|---|---|\n";
  for (std::size_t m = 0; m < pairs.size(); ++m) {
    const observe::Rgb c = colourOf(m);
    md << "| " << results[m].method << " | " << int(c[0]) << ", " << int(c[1]) << ", " << int(c[2])
       << " | " << (results[m].plans > 0 ? fixed(100.0 * results[m].inside_share, 1) + " %" : "-")
       << " | " << (results[m].plans > 0 ? fixed(100.0 * results[m].pooled_share, 1) + " %" : "-")
       << " | " << results[m].plans << " | " << results[m].failed << " | robustness_"
       << fileSafe(results[m].method) << ".png |\n";
  }
  md << "\nMean inside share: the mean over the rotations that gave a path of the share of its "
        "points in free space; pooled share: all inside points over all points. Failed: the "
        "field or planner returned an error, or no path.\n\nrobustness.png: the frame's BEV, "
        "free space tinted green, the original route in white, every method's paths in its "
        "colour. Rows per rotation and method: robustness.csv.\n";
  ORFIELD_RETURN_IF_ERROR(io::writeFileAtomic(options.out_dir / "robustness.md", md.str()));
  return results;
}

}  // namespace orfield::pipeline
