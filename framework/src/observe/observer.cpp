#include "orfield/observe/observer.hpp"

#include <algorithm>
#include <map>
#include <set>

#include "orfield/observe/scan_history.hpp"

namespace orfield::observe {

core::Status ObserverParams::validate() const {
  ORFIELD_RETURN_IF_ERROR(bev.validate());
  if (past_scans < 0 || past_scans > 50) {
    return core::invalidArgument("observation.past_scans = " + std::to_string(past_scans) +
                                 " must be within [0, 50]");
  }
  ORFIELD_RETURN_IF_ERROR(label_free_space.validate());
  ORFIELD_RETURN_IF_ERROR(geometric_free_space.validate());
  ORFIELD_RETURN_IF_ERROR(route.validate());
  ORFIELD_RETURN_IF_ERROR(curve.validate());
  return core::Status::ok();
}

namespace {

template <class T>
core::Status readScalar(const YAML::Node& node, const std::string& key, T* out) {
  if (!node[key]) return core::Status::ok();
  try {
    *out = node[key].as<T>();
  } catch (const YAML::Exception&) {
    return core::invalidArgument("observation." + key + " = '" + YAML::Dump(node[key]) +
                                 "' has the wrong type");
  }
  return core::Status::ok();
}

}  // namespace

core::Expected<ObserverParams> ObserverParams::fromYaml(const YAML::Node& node) {
  ObserverParams p;
  if (!node || node.IsNull()) return p;
  if (!node.IsMap()) return core::invalidArgument("observation must be a map");
  static const std::set<std::string> kKeys = {
      "resolution_m", "rows",          "cols",       "sensor_height_m",  "z_min_m",
      "z_max_m",      "past_scans",    "free_space", "drivable_classes", "route_alignment",
      "swath_m",      "rdp_epsilon_m", "curve",      "clip_distance"};
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    if (!kKeys.count(key))
      return core::invalidArgument("observation." + key + " is not a known key");
  }
  double res = p.bev.geometry.resolution_m;
  int rows = p.bev.geometry.rows, cols = p.bev.geometry.cols;
  ORFIELD_RETURN_IF_ERROR(readScalar(node, "resolution_m", &res));
  ORFIELD_RETURN_IF_ERROR(readScalar(node, "rows", &rows));
  ORFIELD_RETURN_IF_ERROR(readScalar(node, "cols", &cols));
  p.bev.geometry = core::GridGeometry::centred(res, rows, cols);
  ORFIELD_RETURN_IF_ERROR(readScalar(node, "sensor_height_m", &p.bev.sensor_height_m));
  ORFIELD_RETURN_IF_ERROR(readScalar(node, "z_min_m", &p.bev.z_min_m));
  ORFIELD_RETURN_IF_ERROR(readScalar(node, "z_max_m", &p.bev.z_max_m));
  ORFIELD_RETURN_IF_ERROR(readScalar(node, "past_scans", &p.past_scans));
  ORFIELD_RETURN_IF_ERROR(readScalar(node, "swath_m", &p.route.swath_m));
  ORFIELD_RETURN_IF_ERROR(readScalar(node, "rdp_epsilon_m", &p.route.rdp_epsilon_m));
  ORFIELD_RETURN_IF_ERROR(readScalar(node, "clip_distance", &p.initial.clip_distance));
  std::string s;
  if (node["free_space"]) {
    ORFIELD_RETURN_IF_ERROR(readScalar(node, "free_space", &s));
    if (s == "none")
      p.free_space = FreeSpaceSource::kNone;
    else if (s == "labels")
      p.free_space = FreeSpaceSource::kLabels;
    else if (s == "geometric")
      p.free_space = FreeSpaceSource::kGeometric;
    else
      return core::invalidArgument("observation.free_space = '" + s +
                                   "' is not one of: none, labels, geometric");
  }
  if (node["route_alignment"]) {
    ORFIELD_RETURN_IF_ERROR(readScalar(node, "route_alignment", &s));
    if (s == "causal")
      p.route_alignment = RouteAlignment::kCausal;
    else if (s == "dtw")
      p.route_alignment = RouteAlignment::kDtw;
    else
      return core::invalidArgument("observation.route_alignment = '" + s +
                                   "' is not one of: causal, dtw");
  }
  if (node["curve"]) {
    ORFIELD_RETURN_IF_ERROR(readScalar(node, "curve", &s));
    auto kind = parseCurveKind(s);
    if (!kind) return kind.status().withContext("observation");
    p.curve.kind = *kind;
  }
  if (node["drivable_classes"]) {
    try {
      p.label_free_space.drivable = node["drivable_classes"].as<std::vector<std::uint16_t>>();
    } catch (const YAML::Exception&) {
      return core::invalidArgument("observation.drivable_classes must be a list of class ids");
    }
  }
  ORFIELD_RETURN_IF_ERROR(p.validate());
  return p;
}

YAML::Node ObserverParams::toYaml() const {
  static const std::map<FreeSpaceSource, const char*> kFreeSpace = {
      {FreeSpaceSource::kNone, "none"},
      {FreeSpaceSource::kLabels, "labels"},
      {FreeSpaceSource::kGeometric, "geometric"}};
  YAML::Node n(YAML::NodeType::Map);
  n["resolution_m"] = bev.geometry.resolution_m;
  n["rows"] = bev.geometry.rows;
  n["cols"] = bev.geometry.cols;
  n["sensor_height_m"] = bev.sensor_height_m;
  n["z_min_m"] = bev.z_min_m;
  n["z_max_m"] = bev.z_max_m;
  n["past_scans"] = past_scans;
  n["free_space"] = kFreeSpace.at(free_space);
  YAML::Node drivable(YAML::NodeType::Sequence);
  drivable.SetStyle(YAML::EmitterStyle::Flow);
  for (std::uint16_t c : label_free_space.drivable) drivable.push_back(c);
  n["drivable_classes"] = drivable;
  n["route_alignment"] = route_alignment == RouteAlignment::kDtw ? "dtw" : "causal";
  n["swath_m"] = route.swath_m;
  n["rdp_epsilon_m"] = route.rdp_epsilon_m;
  n["curve"] = curve.kind == CurveKind::kPiecewiseCubic ? "piecewise_cubic" : "paper_quadratic";
  n["clip_distance"] = initial.clip_distance;
  return n;
}

std::vector<std::size_t> selectScanIndices(std::size_t run_length, int n) {
  std::vector<std::size_t> out;
  if (run_length == 0) return out;
  for (int k = 1; k <= n; ++k) {
    out.push_back(static_cast<std::size_t>(k) * (run_length - 1) / static_cast<std::size_t>(n + 1));
  }
  out.push_back(run_length - 1);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

core::PointCloud aggregateScans(const core::Frame& current,
                                const std::vector<const core::Frame*>& others) {
  core::PointCloud out = current.cloud;
  const bool labels = current.cloud.hasLabels();
  const core::Pose3 to_current = current.pose.inverse();
  for (const core::Frame* f : others) {
    if (f == nullptr || f == &current) continue;
    const Eigen::Matrix4f t = (to_current * f->pose).matrix().cast<float>();
    for (std::size_t i = 0; i < f->cloud.points.size(); ++i) {
      const core::PointXYZI& p = f->cloud.points[i];
      const Eigen::Vector4f q = t * Eigen::Vector4f(p.x, p.y, p.z, 1.f);
      out.points.push_back({q.x(), q.y(), q.z(), p.intensity});
      if (labels) out.labels.push_back(f->cloud.hasLabels() ? f->cloud.labels[i] : 0u);
    }
  }
  return out;
}

core::Grid<std::uint16_t> voteLabels(const std::vector<core::Grid<std::uint16_t>>& bevs) {
  if (bevs.empty()) return {};
  core::Grid<std::uint16_t> out(bevs.front().geometry(), 0);
  std::vector<std::pair<std::uint16_t, int>> votes;
  for (std::size_t k = 0; k < out.size(); ++k) {
    votes.clear();
    for (const auto& b : bevs) {
      const std::uint16_t l = b.data()[k];
      if (l == 0) continue;
      auto it =
          std::find_if(votes.begin(), votes.end(), [l](const auto& v) { return v.first == l; });
      if (it == votes.end())
        votes.push_back({l, 1});
      else
        ++it->second;
    }
    std::uint16_t best = 0;
    int best_n = 0;
    for (const auto& [l, n] : votes) {
      if (n > best_n || (n == best_n && l < best)) best = l, best_n = n;
    }
    out.data()[k] = best;
  }
  return out;
}

Observer::Observer(ObserverParams params) : params_(std::move(params)), localiser_(params_.route) {}

void Observer::setDtwAlignment(std::vector<std::size_t> route_index_per_frame) {
  dtw_ = std::move(route_index_per_frame);
}

void Observer::remember(std::shared_ptr<const core::Frame> frame) {
  if (!frame) return;
  if (params_.route_alignment == RouteAlignment::kCausal && frame->route &&
      frame->route->size() >= 2) {
    localiser_.update(*frame->route, core::toPose2(frame->pose));
  }
  if (params_.past_scans > 0) {
    history_.push_back(std::move(frame));
    while (history_.size() > scanHistoryFrames(params_.past_scans)) history_.pop_front();
  }
}

core::Expected<core::Observation> Observer::observe(std::shared_ptr<const core::Frame> frame) {
  if (!frame) return core::invalidArgument("observe: frame is null");
  ORFIELD_RETURN_IF_ERROR(
      frame->cloud.validate().withContext("observe: frame " + std::to_string(frame->index)));
  core::Observation obs;
  obs.geometry = params_.bev.geometry;
  obs.ego_in_map = core::toPose2(frame->pose);
  obs.frame = frame;

  // Partial observation: the current scan plus the paper's selection of the past scans kept.
  core::PointCloud cloud;
  if (params_.past_scans > 0 && !history_.empty()) {
    std::vector<const core::Frame*> past;
    const std::vector<std::size_t> pick =
        selectScanIndices(history_.size() + 1, params_.past_scans);
    for (std::size_t i : pick) {
      if (i < history_.size()) past.push_back(history_[i].get());
    }
    cloud = aggregateScans(*frame, past);
  }
  const core::PointCloud& scan = cloud.empty() ? frame->cloud : cloud;
  obs.bev = rasterizeBev(scan, params_.bev);
  if (scan.hasLabels()) obs.labels = rasterizeLabels(scan, params_.bev);

  if (params_.free_space == FreeSpaceSource::kLabels && obs.labels) {
    obs.free_space = freeSpaceFromLabels(*obs.labels, params_.label_free_space);
  } else if (params_.free_space == FreeSpaceSource::kGeometric && !scan.empty()) {
    auto fs = geometricFreeSpace(scan, params_.bev, params_.geometric_free_space);
    if (!fs) return fs.status();
    obs.free_space = std::move(fs.value());
  }
  if (frame->ground_truth && !frame->ground_truth->full_observation.empty()) {
    const core::PointCloud& full = frame->ground_truth->full_observation;
    if (full.hasLabels()) {
      obs.full_free_space =
          freeSpaceFromLabels(rasterizeLabels(full, params_.bev), params_.label_free_space);
    } else {
      auto fs = geometricFreeSpace(full, params_.bev, params_.geometric_free_space);
      if (fs) obs.full_free_space = std::move(fs.value());
    }
  }

  if (frame->route && frame->route->size() >= 2) {
    std::optional<std::size_t> matched;
    if (params_.route_alignment == RouteAlignment::kDtw && frame->index >= 0 &&
        static_cast<std::size_t>(frame->index) < dtw_.size()) {
      matched = dtw_[static_cast<std::size_t>(frame->index)];
    } else {
      matched = localiser_.update(*frame->route, obs.ego_in_map);
    }
    if (matched) {
      auto window = extractRouteWindow(*frame->route, *matched, obs.ego_in_map, params_.route);
      if (!window) return window.status();
      obs.route_window = window->points;
      obs.route_matched = window->matched;
      auto curve = fitCurve(obs.route_window, params_.curve);
      if (curve) {
        obs.curve = curve->path();
        core::OrField field;
        core::Grid<float> distance;
        initialFieldFromCurve(*curve, obs.geometry, params_.initial, &field, &distance);
        obs.initial_field = std::move(field);
        obs.distance_map = std::move(distance);
      }
    }
  }

  if (params_.past_scans > 0) {
    history_.push_back(frame);
    while (history_.size() > scanHistoryFrames(params_.past_scans)) history_.pop_front();
  }
  return obs;
}

}  // namespace orfield::observe
