#include "orfield/plan/field_bezier.hpp"

#include <limits>

#include "orfield/plan/bezier.hpp"
#include "orfield/plan/planning_circle.hpp"
#include "plan_common.hpp"

namespace orfield::plan {

core::Status FieldBezierParams::validate() const {
  if (!(radius_m > 0.0) || !std::isfinite(radius_m)) {
    return core::invalidArgument("radius_m = " + std::to_string(radius_m) + " must be > 0");
  }
  if (!(control_ratio >= 0.0 && control_ratio <= 1.0)) {
    return core::invalidArgument("control_ratio = " + std::to_string(control_ratio) +
                                 " must be in [0, 1]");
  }
  if (segments < 1 || segments > 4096) {
    return core::invalidArgument("segments = " + std::to_string(segments) +
                                 " must be in [1, 4096]");
  }
  return EnergyOptions{obstacle_weight, nullptr}.validate();
}

core::Status planFieldBezier(const plugin::PlanRequest& request, const FieldBezierParams& params,
                             plugin::PlanResult* result) {
  const detail::Stopwatch clock;
  ORFIELD_RETURN_IF_ERROR(detail::checkRequest(request, result, /*needs_field=*/true));
  ORFIELD_RETURN_IF_ERROR(params.validate());
  const core::OrField& field = *request.field;
  const core::Grid<std::uint8_t>* free = detail::matchingFreeSpace(request);
  const FieldEnergy energy(field, {params.obstacle_weight, free});
  plugin::PlanDebug& debug = result->debug;
  if (params.obstacle_weight > 0.0 && free == nullptr) {
    debug.note = "obstacle_weight set but no matching free space: field energy only; ";
  }

  const Eigen::Vector2d p0 = request.start.translation();
  const Eigen::Vector2d t0 =
      params.use_start_heading ? request.start.heading() : Eigen::Vector2d(1.0, 0.0);
  const std::vector<core::CellIndex> ring =
      planningCircleCells(field.geometry(), p0, params.radius_m);
  if (ring.empty()) {
    debug.status = plugin::PlanStatus::kNoSolution;
    debug.time_ms = clock.ms();
    return core::invalidArgument("planning circle of radius_m = " +
                                 std::to_string(params.radius_m) + " lies outside the field");
  }
  if (params.record_candidates) debug.candidates.reserve(ring.size());

  double best = std::numeric_limits<double>::infinity();
  core::Path curve;
  std::size_t scored = 0;
  for (const core::CellIndex& cell : ring) {
    if (scored > 0 && scored % 32 == 0 && clock.ms() > request.time_budget_ms) break;
    const Eigen::Vector2d p3 = field.geometry().centreOf(cell);
    const Eigen::Vector2f f = field.at(cell);
    const float fn = f.norm();
    const Eigen::Vector2d t1 =
        fn > 1e-6f ? Eigen::Vector2d((f / fn).cast<double>()) : Eigen::Vector2d::Zero();
    curve = sampleBezier(CubicBezier::fromTangents(p0, t0, p3, t1, params.control_ratio),
                         params.segments);
    const double e = energy.path(curve, best);
    ++scored;
    if (e < best) {
      best = e;
      result->path = curve;
    }
    if (params.record_candidates) debug.candidates.push_back(curve);
  }

  debug.iterations = static_cast<int>(scored);
  debug.energy = best;
  if (scored < ring.size()) {
    debug.status = plugin::PlanStatus::kApproximateSolution;
    debug.note += "time budget ran out after " + std::to_string(scored) + " of " +
                  std::to_string(ring.size()) + " candidates";
  } else {
    debug.status = plugin::PlanStatus::kExactSolution;
    debug.note += std::to_string(scored) + " candidates";
  }
  debug.time_ms = clock.ms();
  return core::Status::ok();
}

}  // namespace orfield::plan
