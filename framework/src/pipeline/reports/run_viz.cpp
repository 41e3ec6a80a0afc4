#include "orfield/pipeline/reports/run_viz.hpp"

#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "orfield/config/experiment.hpp"
#include "orfield/eval/fusion.hpp"
#include "orfield/eval/panel_picture.hpp"
#include "orfield/eval/trajectory_picture.hpp"
#include "orfield/io/atomic_file.hpp"
#include "orfield/observe/picture.hpp"
#include "orfield/pipeline/reports/frame_panels.hpp"
#include "orfield/pipeline/reports/method_style.hpp"
#include "orfield/plan/plan_picture.hpp"

namespace fs = std::filesystem;

namespace orfield::pipeline {
namespace {

using namespace panel_colour;  // NOLINT: the overlay colours

std::string fmtMetres(double m) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g m", m);
  return buf;
}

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

// Every method's path over the BEV (free space tinted green), with paths.md listing the colours.
core::Status drawPathsPanel(const fs::path& dir, const std::string& tag,
                            const core::Observation& obs, const core::Path& truth,
                            const std::vector<ResultRecord>& rows) {
  observe::RgbImage bev = observe::bevPicture(obs.bev);
  if (obs.free_space) {
    for (std::size_t k = 0; k < obs.free_space->size(); ++k) {
      if (obs.free_space->data()[k])
        bev.rgb[3 * k + 1] = std::max<std::uint8_t>(bev.rgb[3 * k + 1], 70);
    }
  }
  eval::GridCanvas canvas =
      eval::gridCanvas(observe::upscale(bev, kPanelScale), obs.geometry, kPanelScale);
  eval::PanelText text;
  if (obs.free_space)
    text.legend.push_back({"free space (green)", {0, 110, 0}, eval::LineStyle::kSolid});
  eval::drawEgoPath(&canvas, obs.route_window, kCurveGrey, 2, eval::LineStyle::kDashed);
  text.legend.push_back({"OSM route window", kCurveGrey, eval::LineStyle::kDashed});
  eval::drawEgoPathOutlined(&canvas, truth, kWhite, kBlack, 3);
  text.legend.push_back({"ground truth", kWhite, eval::LineStyle::kOutlined});
  std::ostringstream md;
  md << "# " << tag
     << "_paths.png\n\nWhite: ground truth; grey dashes: OSM route window; green tint: free "
        "space.\n\n| method | colour (RGB) |\n|---|---|\n";
  for (const ResultRecord& row : rows) {
    const observe::Rgb c = methodColour(static_cast<std::size_t>(row.pair));
    const std::string method = config::Experiment::methodName(row.field, row.planner);
    eval::drawEgoPath(&canvas, row.path, c, 2);
    text.legend.push_back({method, c, eval::LineStyle::kSolid});
    md << "| " << method << " | " << int(c[0]) << ", " << int(c[1]) << ", " << int(c[2]) << " |\n";
  }
  const std::string category = rows.empty() ? std::string() : rows.front().category;
  const std::string sequence = rows.empty() ? std::string() : rows.front().sequence;
  const std::int64_t frame = rows.empty() ? 0 : rows.front().frame;
  text.title = panelTitle({sequence, frame, category}, "every method's path over the BEV");
  text.key = eval::DirectionKey::kForward;
  ORFIELD_RETURN_IF_ERROR(observe::writePng(dir / (tag + "_paths.png"),
                                            eval::composePanel(canvas.image, canvas.view, text)));
  return io::writeFileAtomic(dir / (tag + "_paths.md"), md.str());
}

}  // namespace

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

void RunViz::drawPlan(const std::string& /*sequence*/, std::int64_t /*frame*/,
                      const ResultRecord& row, const core::OrField* field,
                      const plugin::PlanResult& result, const core::Observation& /*observation*/) {
  pending_.push_back({row, field, result});
}

void RunViz::drawPlanPanel(const std::string& tag, const core::Observation& obs,
                           const core::Path& truth, const ResultRecord& row,
                           const core::OrField* field, const plugin::PlanResult& result) {
  const std::string method = config::Experiment::methodName(row.field, row.planner);
  const fs::path png = dir_ / (tag + "_plan_" + fileSafe(method) + ".png");
  const core::OrField zero = core::OrField::uniform(obs.geometry, {0.f, 0.f});
  plan::PlanPictureOptions options;
  options.scale = kPanelScale;
  options.path_colour = methodColour(static_cast<std::size_t>(row.pair));
  eval::PanelText text;
  observe::RgbImage free;
  if (!field && obs.free_space) {  // no field: the free space the planner searches
    free = observe::upscale(observe::maskPicture(*obs.free_space, kFreeGreen, {35, 35, 35}),
                            kPanelScale);
    options.background = &free;
    text.legend.push_back({"free space", kFreeGreen, eval::LineStyle::kSolid});
  }
  auto picture = plan::planPicture(field ? *field : zero, result, {}, options);
  if (!picture) return note(picture.status().withContext(png.string()));
  eval::GridCanvas canvas = eval::gridCanvas(std::move(picture.value()), obs.geometry, kPanelScale);
  drawPanelContext(&canvas, obs, truth, &text.legend);
  // The plan again on top, so the context lines never hide it.
  eval::drawEgoPathOutlined(&canvas, result.path, options.path_colour, kBlack, 4);
  text.legend.push_back({method + " plan", options.path_colour, eval::LineStyle::kOutlined});
  if (!result.debug.tree.empty())
    text.legend.push_back({"tree", kWhite, eval::LineStyle::kOutlined});
  if (!result.debug.candidates.empty()) {
    text.legend.push_back({"candidates", kCurveGrey, eval::LineStyle::kOutlined});
  }
  // The ego (forward = the panel's +y) on top of everything.
  drawEgoArrow(&canvas, &text.legend);
  text.title =
      panelTitle({row.sequence, row.frame, row.category}, method + (field ? "" : " (no field)"));
  text.key = field ? eval::DirectionKey::kFieldDirection : eval::DirectionKey::kForward;
  note(observe::writePng(png, eval::composePanel(canvas.image, canvas.view, text)));
}

void RunViz::drawFrameImpl(const std::string& sequence, std::int64_t frame,
                           const core::Observation& obs, const core::Path& truth,
                           const std::map<std::string, const core::OrField*>& fields,
                           const std::vector<ResultRecord>& rows) {
  const std::string tag = frameTag(sequence, frame);
  const std::string category = rows.empty() ? std::string() : rows.front().category;
  for (const auto& [id, field] : fields) {
    note(observe::writePng(
        dir_ / (tag + "_field_" + fileSafe(id) + ".png"),
        composed(fieldPanel({sequence, frame, category}, id, *field, obs, truth))));
  }
  for (const PendingPlan& p : pending_) drawPlanPanel(tag, obs, truth, p.row, p.field, p.result);
  pending_.clear();
  note(drawPathsPanel(dir_, tag, obs, truth, rows));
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
      layers.push_back(
          {method, std::move(fused.waypoints_map), methodColour(static_cast<std::size_t>(pair))});
    }
    const core::Path route = readRoute(dir / ("route_" + sequence + ".csv"));
    if (truth[sequence].size() >= 2) {
      eval::TrajectoryPictureOptions options;
      options.title = "seq " + sequence + " | fused trajectories (waypoint " +
                      fmtMetres(params->lookahead_m) + " ahead, last " +
                      std::to_string(params->window_steps) + " plans) | " +
                      std::to_string(truth[sequence].size()) + " frames";
      ORFIELD_RETURN_IF_ERROR(
          eval::writeTrajectoryPicture(dir / "viz" / ("fused_" + fileSafe(sequence) + ".png"),
                                       truth[sequence], route, layers, options));
    }
  }
  return md.str();
}

}  // namespace orfield::pipeline
