#include "orfield/pipeline/run_viz.hpp"

#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "orfield/config/experiment.hpp"
#include "orfield/eval/fusion.hpp"
#include "orfield/eval/trajectory_picture.hpp"
#include "orfield/observe/picture.hpp"
#include "orfield/plan/plan_picture.hpp"

namespace fs = std::filesystem;

namespace orfield::pipeline {
namespace {

const observe::Rgb kPalette[] = {{230, 25, 75},   {60, 180, 75},  {0, 130, 200},  {245, 130, 48},
                                 {145, 30, 180},  {70, 240, 240}, {240, 50, 230}, {210, 245, 60},
                                 {250, 190, 212}, {0, 128, 128},  {170, 110, 40}, {128, 0, 0}};

std::string frameTag(const std::string& sequence, std::int64_t frame) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%06lld", static_cast<long long>(frame));
  return fileSafe(sequence) + "_" + buf;
}

// Distance from p to the polyline.
double distanceToPath(const Eigen::Vector2d& p, const core::Path& path) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Eigen::Vector2d a = path.points[i], d = path.points[i + 1] - a;
    const double len2 = d.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (a + t * d - p).norm());
  }
  if (path.size() == 1) best = (path.points[0] - p).norm();
  return best;
}

core::Path readRoute(const fs::path& file) {
  core::Path route;
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    double x = 0.0, y = 0.0;
    if (std::sscanf(line.c_str(), "%lf,%lf", &x, &y) == 2) route.points.emplace_back(x, y);
  }
  return route;
}

}  // namespace

observe::Rgb methodColour(std::size_t index) { return kPalette[index % std::size(kPalette)]; }

std::string fileSafe(const std::string& name) {
  std::string out;
  for (char c : name) {
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '.' || c == '_') {
      out += c;
    } else if (c == '\'') {
      out += "_prime";
    } else {
      out += '_';
    }
  }
  return out;
}

RunViz::RunViz(fs::path dir, int every, int max_frames)
    : dir_(std::move(dir)), every_(every), max_frames_(max_frames) {}

bool RunViz::wants() {
  if (every_ <= 0 || drawn_ >= max_frames_) return false;
  const bool yes = (asked_++ % every_) == 0;
  if (yes) {
    ++drawn_;
    std::error_code ec;
    fs::create_directories(dir_, ec);
  }
  return yes;
}

void RunViz::note(const core::Status& status) {
  if (status.isOk() || warned_) return;
  warned_ = true;
  spdlog::warn("viz: {} (further picture errors are not reported)", status.toString());
}

void RunViz::drawPlan(const std::string& sequence, std::int64_t frame, const ResultRecord& row,
                      const core::OrField* field, const plugin::PlanResult& result,
                      const core::Observation& observation) {
  const core::OrField zero = core::OrField::uniform(observation.geometry, {0.f, 0.f});
  const fs::path png =
      dir_ / (frameTag(sequence, frame) + "_plan_" +
              fileSafe(config::Experiment::methodName(row.field, row.planner)) + ".png");
  note(plan::writePlanPicture(png, field ? *field : zero, result));
}

void RunViz::drawFrameImpl(const std::string& sequence, std::int64_t frame,
                           const core::Observation& obs, const core::Path& truth,
                           const std::map<std::string, const core::OrField*>& fields,
                           const std::vector<ResultRecord>& rows) {
  const std::string tag = frameTag(sequence, frame);
  for (const auto& [id, field] : fields) {
    observe::RgbImage img = observe::fieldPicture(*field, 20);
    observe::drawPath(&img, obs.geometry, obs.route_window, {128, 128, 128}, 1);
    observe::drawPath(&img, obs.geometry, obs.curve, {255, 255, 255}, 1);
    observe::drawPath(&img, obs.geometry, truth, {0, 0, 0}, 2);
    note(observe::writePng(dir_ / (tag + "_field_" + fileSafe(id) + ".png"), img));
  }
  observe::RgbImage img = observe::bevPicture(obs.bev);
  if (obs.free_space) {
    for (std::size_t k = 0; k < obs.free_space->size(); ++k) {
      if (obs.free_space->data()[k])
        img.rgb[3 * k + 1] = std::max<std::uint8_t>(img.rgb[3 * k + 1], 70);
    }
  }
  observe::drawPath(&img, obs.geometry, obs.route_window, {128, 128, 128}, 1);
  observe::drawPath(&img, obs.geometry, truth, {255, 255, 255}, 3);
  std::ostringstream legend;
  legend << "# " << tag
         << "_paths.png\n\nWhite: ground truth; grey: OSM route window; green "
            "tint: free space.\n\n| method | colour (RGB) |\n|---|---|\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const observe::Rgb c = methodColour(i);
    observe::drawPath(&img, obs.geometry, rows[i].path, c, 2);
    legend << "| " << config::Experiment::methodName(rows[i].field, rows[i].planner) << " | "
           << int(c[0]) << ", " << int(c[1]) << ", " << int(c[2]) << " |\n";
  }
  note(observe::writePng(dir_ / (tag + "_paths.png"), img));
  std::ofstream(dir_ / (tag + "_paths.md")) << legend.str();
}

core::Expected<std::string> writeSequencePictures(const fs::path& dir,
                                                  const std::vector<ResultRecord>& records,
                                                  const RunInfo& info,
                                                  const EvaluationSettings& settings) {
  auto params = eval::FusionParams::fromYaml(settings.fusion);
  if (!params) return params.status().withContext("evaluation.fusion");
  // sequence -> method -> steps (records are sorted by sequence, frame, pair)
  std::map<std::string, std::map<int, std::vector<eval::PlanStep>>> steps;
  std::map<std::string, core::Path> truth;
  for (const ResultRecord& r : records) {
    if (r.pair == 0) truth[r.sequence].points.push_back(r.ego_in_map.translation());
    eval::PlanStep s;
    s.frame = r.frame;
    s.ego_in_map = r.ego_in_map;
    if (!r.failed()) s.plan_ego = r.path;
    steps[r.sequence][r.pair].push_back(std::move(s));
  }
  std::ostringstream md;
  if (steps.empty()) return std::string();
  md << "## Fused trajectories\n\nEach step's waypoint " << params->lookahead_m
     << " m ahead, fused over the last " << params->window_steps << " plans (prior variance "
     << params->prior_variance_m2 << " m^2 + " << params->variance_growth_m2_per_m
     << " m^2 per metre ahead); error = mean distance of the fused waypoints to the driven "
        "trajectory.\n\n| sequence | method | waypoints | mean error [m] | picture |\n"
        "|---|---|---|---|---|\n";
  std::error_code ec;
  fs::create_directories(dir / "viz", ec);
  for (const auto& [sequence, methods] : steps) {
    std::vector<eval::TrajectoryLayer> layers;
    for (const auto& [pair, plan_steps] : methods) {
      const std::string method =
          config::Experiment::methodName(info.pairs[pair].first, info.pairs[pair].second);
      eval::FusedTrajectory fused = eval::fuseTrajectory(plan_steps, params.value());
      double sum = 0.0;
      for (const Eigen::Vector2d& p : fused.waypoints_map.points)
        sum += distanceToPath(p, truth[sequence]);
      const std::size_t n = fused.waypoints_map.size();
      char err[32];
      std::snprintf(err, sizeof err, "%.2f", n ? sum / n : 0.0);
      md << "| " << sequence << " | " << method << " | " << n << " | " << (n ? err : "-")
         << " | viz/fused_" << fileSafe(sequence) << ".png |\n";
      layers.push_back({method, std::move(fused.waypoints_map)});
    }
    const core::Path route = readRoute(dir / ("route_" + sequence + ".csv"));
    if (truth[sequence].size() >= 2) {
      ORFIELD_RETURN_IF_ERROR(eval::writeTrajectoryPicture(
          dir / "viz" / ("fused_" + fileSafe(sequence) + ".png"), truth[sequence], route, layers));
    }
  }
  return md.str();
}

}  // namespace orfield::pipeline
