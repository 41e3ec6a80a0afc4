// end_to_end (En.): the paper's end-to-end baseline (after Xu et al. 2022). A trained network
// (learn::TrajectoryModel) reads the BEV of the scan and the OSM route rasters and predicts the
// future path directly as K waypoints; no field, no search. Field-free, like Mo.
#include <chrono>

#include "orfield/learn/shipped_model.hpp"
#include "orfield/learn/trajectory_model.hpp"
#include "orfield/plugin/register.hpp"

namespace orfield_end_to_end {

using orfield::core::Status;
using orfield::plugin::PlanStatus;

class EndToEndPlanner : public orfield::plugin::Planner {
 public:
  Status configure(const orfield::plugin::PluginContext& context) override {
    threads_ = context.params["threads"].as<int>();
    if (threads_ < 1 || threads_ > 64) {
      return orfield::core::invalidArgument("end_to_end: threads = " + std::to_string(threads_) +
                                            " must be in [1, 64]");
    }
    std::filesystem::path file = context.params["model"].as<std::string>();
    if (file.empty()) {
      auto shipped = orfield::learn::shippedModelPath(orfield::learn::kShippedTrajectoryModelName);
      if (!shipped) return shipped.status().withContext("end_to_end");
      file = *shipped;
    } else if (file.is_relative() && !context.config_dir.empty()) {
      file = context.config_dir / file;
    }
    auto model = orfield::learn::TrajectoryModel::load(file);
    if (!model) return model.status().withContext("end_to_end: model");
    model_ = std::make_unique<orfield::learn::TrajectoryModel>(std::move(*model));
    return warmUp();
  }

  Status plan(const orfield::plugin::PlanRequest& request,
              orfield::plugin::PlanResult* result) override {
    if (result == nullptr) return orfield::core::invalidArgument("result must not be null");
    const auto t0 = std::chrono::steady_clock::now();
    result->debug = {};
    result->debug.status = PlanStatus::kInvalidInput;
    ORFIELD_RETURN_IF_ERROR(checkInput(request));
    const auto elapsed_ms = [&t0] {
      return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
          .count();
    };
    if (request.time_budget_ms < inference_ms_) {  // cannot stop a forward pass half-way
      result->path = fromStart(routeAhead(*request.observation), request.start);
      result->debug.status = PlanStatus::kApproximateSolution;
      result->debug.note = "budget " + std::to_string(request.time_budget_ms) + " ms < inference " +
                           std::to_string(inference_ms_) + " ms: followed the route window";
      result->debug.time_ms = elapsed_ms();
      return Status::ok();
    }
    auto path = model_->predictPath(*request.observation, threads_);
    if (!path) return path.status().withContext("end_to_end");
    result->path = fromStart(*path, request.start);
    result->debug.status = PlanStatus::kExactSolution;
    result->debug.iterations = 1;
    result->debug.time_ms = elapsed_ms();
    inference_ms_ = 0.8 * inference_ms_ + 0.2 * result->debug.time_ms;
    result->debug.note = "predicted " + std::to_string(path->size() - 1) + " waypoints";
    return Status::ok();
  }

 private:
  // One forward on zeros: LibTorch allocates its buffers on the first call, which would
  // otherwise make the first frame several times slower than the others.
  // Also measures the time of a forward pass: the first estimate of inference_ms_.
  Status warmUp() {
    const auto& c = model_->card();
    const std::vector<float> zeros(
        static_cast<std::size_t>(c.network.inputChannels()) * c.rows * c.cols, 0.f);
    ORFIELD_RETURN_IF_ERROR(model_->predictWaypoints(zeros, threads_).status());
    const auto t0 = std::chrono::steady_clock::now();
    auto w = model_->predictWaypoints(zeros, threads_);
    inference_ms_ =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return w ? Status::ok() : w.status().withContext("end_to_end: warm-up");
  }

  // The best effort when the budget is shorter than a forward pass: the route window from its
  // matched point on, up to the network's reach.
  orfield::core::Path routeAhead(const orfield::core::Observation& obs) const {
    const auto& spec = model_->card().network;
    const double reach_m = spec.waypoints * spec.waypoint_spacing_m;
    orfield::core::Path out;
    out.points.emplace_back(0.0, 0.0);
    double length = 0.0;
    const auto& pts = obs.route_window.points;
    for (std::size_t i = std::min(obs.route_matched, pts.size()); i < pts.size(); ++i) {
      if (pts[i].x() <= 0.0 && out.size() == 1) continue;  // behind the ego
      length += (pts[i] - out.points.back()).norm();
      out.points.push_back(pts[i]);
      if (length >= reach_m) break;
    }
    return out;
  }

  Status checkInput(const orfield::plugin::PlanRequest& request) const {
    if (!model_) return orfield::core::failedPrecondition("end_to_end: plan() before configure()");
    if (request.observation == nullptr) {
      return orfield::core::invalidArgument("end_to_end needs the observation (BEV and route)");
    }
    if (request.observation->route_window.empty()) {
      return orfield::core::failedPrecondition(
          "end_to_end: the observation has no route window (no OSM route near the ego)");
    }
    const orfield::core::Pose2& s = request.start;
    if (!std::isfinite(s.x) || !std::isfinite(s.y) || !std::isfinite(s.yaw)) {
      return orfield::core::invalidArgument("end_to_end: the start pose is not finite");
    }
    return Status::ok();
  }

  // The network predicts from the ego origin; a request that starts elsewhere gets the path
  // moved onto its start pose (ego frame).
  static orfield::core::Path fromStart(const orfield::core::Path& ego_path,
                                       const orfield::core::Pose2& start) {
    orfield::core::Path out;
    for (const auto& p : ego_path.points) {
      out.points.push_back(start.translation() + start.rotation() * p);
    }
    return out;
  }

  int threads_ = 1;
  double inference_ms_ = 0.0;  // running estimate of one forward pass (warm-up, then each call)
  std::unique_ptr<orfield::learn::TrajectoryModel> model_;
};

}  // namespace orfield_end_to_end

ORFIELD_REGISTER_PLANNER(orfield_end_to_end::EndToEndPlanner, "end_to_end",
                         "En.: the end-to-end baseline, waypoints predicted from BEV and route");
