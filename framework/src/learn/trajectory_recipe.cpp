// The end-to-end baseline's recipe (sample_recipe.hpp): the run-time observation of a frame with
// a perturbed OSM route, the driven future as waypoints, a left-right mirror.
#include <cmath>

#include "model_input.hpp"
#include "orfield/learn/sample_recipe.hpp"
#include "orfield/observe/sequence_frame.hpp"

namespace orfield::learn {

namespace {

struct TrajectoryFrame : PoolFrame {
  std::shared_ptr<const core::Frame> frame;  // scan, pose, route; future_ego only
};

// The route rotated by `angle` about `centre` and shifted by `shift` (map frame).
std::shared_ptr<const core::Path> perturbedRoute(const core::Path& route,
                                                 const Eigen::Vector2d& centre, double angle,
                                                 const Eigen::Vector2d& shift) {
  const Eigen::Rotation2Dd rot(angle);
  auto out = std::make_shared<core::Path>();
  out->points.reserve(route.size());
  for (const auto& p : route.points) out->points.push_back(centre + rot * (p - centre) + shift);
  return out;
}

// The route window from its matched point on (the ego's progress along the route).
core::Path routeAhead(const core::Observation& obs) {
  core::Path ahead;
  const auto& pts = obs.route_window.points;
  for (std::size_t i = std::min(obs.route_matched, pts.size()); i < pts.size(); ++i) {
    ahead.points.push_back(pts[i]);
  }
  return ahead;
}

// Mirrors a sample about the body x axis: columns reversed (the grid is centred on the ego),
// the initial field's y and every waypoint's y negated.
void mirror(observe::SampleTensors* s) {
  const std::size_t rows = static_cast<std::size_t>(s->rows),
                    cols = static_cast<std::size_t>(s->cols);
  for (std::size_t ch = 0; ch < 6; ++ch) {
    for (std::size_t r = 0; r < rows; ++r) {
      float* row = s->input.data() + (ch * rows + r) * cols;
      std::reverse(row, row + cols);
      if (ch == 4)
        for (std::size_t c = 0; c < cols; ++c) row[c] = -row[c];
    }
  }
  for (auto* v : {&s->waypoints, &s->route_waypoints}) {
    for (std::size_t k = 1; k < v->size(); k += 2) (*v)[k] = -(*v)[k];
  }
}

class TrajectoryRecipe : public SampleRecipe {
 public:
  TrajectoryRecipe(observe::ObserverParams observation, TrajectorySampleParams params)
      : observation_(std::move(observation)), params_(params) {
    observation_.free_space = observe::FreeSpaceSource::kNone;  // the network does not read it
  }

  core::Expected<std::shared_ptr<const PoolFrame>> load(const io::KittiSequence& sequence,
                                                        std::size_t index) const override {
    observe::SequenceFrameOptions options;
    options.full_scans = 1;
    auto frame = observe::loadSequenceFrame(sequence, index, options);
    if (!frame) return frame.status();
    if (frame->ground_truth) frame->ground_truth->full_observation = {};  // not needed
    auto out = std::make_shared<TrajectoryFrame>();
    out->frame = std::make_shared<const core::Frame>(std::move(*frame));
    return std::shared_ptr<const PoolFrame>(std::move(out));
  }

  core::Expected<std::optional<observe::SampleTensors>> draw(const PoolFrame& pool_frame,
                                                             std::mt19937_64* rng) const override {
    const core::Frame& f = *static_cast<const TrajectoryFrame&>(pool_frame).frame;
    if (!f.route || f.route->empty() || !f.ground_truth ||
        f.ground_truth->future_ego.lengthM() < params_.min_future_m) {
      return std::optional<observe::SampleTensors>();
    }
    auto obs = observeWithNoise(f, rng);
    if (!obs) return obs.status();
    if (!obs->initial_field || obs->route_window.empty()) {
      return std::optional<observe::SampleTensors>();
    }
    observe::SampleTensors s;
    s.rows = obs->geometry.rows;
    s.cols = obs->geometry.cols;
    auto input = stackChannels(*obs, {0, 1, 2, 3, 4, 5});
    if (!input) return input.status();
    s.input = std::move(*input);
    waypointsAlong(f.ground_truth->future_ego, params_.waypoints, params_.spacing_m, &s.waypoints,
                   &s.waypoint_valid);
    std::vector<float> unused;
    waypointsAlong(routeAhead(*obs), params_.waypoints, params_.spacing_m, &s.route_waypoints,
                   &unused);
    if (std::uniform_real_distribution<double>(0.0, 1.0)(*rng) < params_.mirror_probability) {
      mirror(&s);
    }
    return std::optional<observe::SampleTensors>(std::move(s));
  }

 private:
  core::Expected<core::Observation> observeWithNoise(const core::Frame& f,
                                                     std::mt19937_64* rng) const {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double angle = u(*rng) * params_.route_rotate_deg * M_PI / 180.0;
    const Eigen::Vector2d shift(u(*rng) * params_.route_shift_m, u(*rng) * params_.route_shift_m);
    auto noisy = std::make_shared<core::Frame>(f);
    noisy->route = perturbedRoute(*f.route, f.pose.translation().head<2>(), angle, shift);
    observe::Observer observer(observation_);  // localises from scratch: no history
    return observer.observe(noisy);
  }

  observe::ObserverParams observation_;
  TrajectorySampleParams params_;
};

}  // namespace

core::Status TrajectorySampleParams::validate() const {
  auto bad = [](const std::string& key, double v, const std::string& allowed) {
    return core::invalidArgument("trajectory." + key + " = " + std::to_string(v) + " must be " +
                                 allowed);
  };
  if (waypoints < 2 || waypoints > 200) return bad("waypoints", waypoints, "in [2, 200]");
  if (!(spacing_m >= 0.1 && spacing_m <= 10)) return bad("spacing_m", spacing_m, "in [0.1, 10]");
  if (!(mirror_probability >= 0 && mirror_probability <= 1))
    return bad("mirror_probability", mirror_probability, "in [0, 1]");
  if (!(route_shift_m >= 0 && route_shift_m <= 20))
    return bad("route_shift_m", route_shift_m, "in [0, 20] m");
  if (!(route_rotate_deg >= 0 && route_rotate_deg <= 45))
    return bad("route_rotate_deg", route_rotate_deg, "in [0, 45] deg");
  if (!(min_future_m >= 0 && min_future_m <= 1000))
    return bad("min_future_m", min_future_m, "in [0, 1000] m");
  return core::Status::ok();
}

std::shared_ptr<const SampleRecipe> trajectoryRecipe(const observe::ObserverParams& observation,
                                                     const TrajectorySampleParams& params) {
  return std::make_shared<TrajectoryRecipe>(observation, params);
}

void waypointsAlong(const core::Path& path, int waypoints, double spacing_m, std::vector<float>* xy,
                    std::vector<float>* valid) {
  xy->assign(2 * static_cast<std::size_t>(waypoints), 0.f);
  valid->assign(static_cast<std::size_t>(waypoints), 0.f);
  if (path.empty()) return;
  std::size_t seg = 0;
  double seg_start = 0.0;  // arc length at path.points[seg]
  Eigen::Vector2d last = path.points.front();
  for (int k = 0; k < waypoints; ++k) {
    const double s = (k + 1) * spacing_m;
    while (seg + 1 < path.size() &&
           seg_start + (path.points[seg + 1] - path.points[seg]).norm() < s) {
      seg_start += (path.points[seg + 1] - path.points[seg]).norm();
      ++seg;
    }
    if (seg + 1 < path.size()) {
      const Eigen::Vector2d a = path.points[seg], b = path.points[seg + 1];
      const double len = (b - a).norm();
      last = len > 0 ? a + (b - a) * ((s - seg_start) / len) : a;
      (*valid)[static_cast<std::size_t>(k)] = 1.f;
    } else {
      last = path.points.back();
    }
    (*xy)[2 * static_cast<std::size_t>(k)] = static_cast<float>(last.x());
    (*xy)[2 * static_cast<std::size_t>(k) + 1] = static_cast<float>(last.y());
  }
}

}  // namespace orfield::learn
