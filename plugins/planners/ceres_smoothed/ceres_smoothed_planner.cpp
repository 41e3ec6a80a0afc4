// ceres_smoothed: runs a base planner (by id), resamples its path and optimises the waypoints with
// Ceres: field alignment (field sampled with ceres::BiCubicInterpolator), curvature, spacing,
// start heading and, when free space exists, distance to obstacles (EDT). The start point is
// fixed. The smoothed path is returned only if its field energy + curvature cost is lower than
// the base path's; otherwise the base path is returned and the debug note says so.
#include <ceres/ceres.h>
#include <ceres/cubic_interpolation.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <vector>

#include "orfield/observe/distance_transform.hpp"
#include "orfield/plan/field_energy.hpp"
#include "orfield/plugin/register.hpp"

namespace orfield_ceres_smoothed {

using orfield::core::Status;
using FieldGrid = ceres::Grid2D<float, 2>;
using FieldInterp = ceres::BiCubicInterpolator<FieldGrid>;
using DistGrid = ceres::Grid2D<float, 1>;
using DistInterp = ceres::BiCubicInterpolator<DistGrid>;

struct Params {
  std::string base;
  double spacing_m = 1.0;
  double field_weight = 4.0;
  double curvature_weight = 1.0;
  double spacing_weight = 1.0;
  double heading_weight = 10.0;
  double obstacle_weight = 1.0;
  double safety_distance_m = 1.0;
  int max_iterations = 30;

  Status validate() const {
    if (base.empty()) return orfield::core::invalidArgument("base must name a planner id");
    if (!(spacing_m > 0.0)) {
      return orfield::core::invalidArgument("spacing_m = " + std::to_string(spacing_m) +
                                            " must be > 0");
    }
    for (double w : {field_weight, curvature_weight, spacing_weight, heading_weight,
                     obstacle_weight, safety_distance_m}) {
      if (!(w >= 0.0) || !std::isfinite(w)) {
        return orfield::core::invalidArgument(
            "weights and safety_distance_m must be finite and >= 0");
      }
    }
    return Status::ok();
  }
};

// Grid geometry as plain numbers for the cost functors (continuous cell coordinates of the
// bicubic grids put cell centres on integers).
struct Frame {
  double front_m, left_m, res_m;
  template <class T>
  void toGrid(const T* p, T* r, T* c) const {
    *r = (T(front_m) - p[0]) / T(res_m) - T(0.5);
    *c = (T(left_m) - p[1]) / T(res_m) - T(0.5);
  }
};

// Residual sqrt(w) * (|f| u - f) on the segment a -> b, f sampled at its midpoint.
struct FieldAlignment {
  const FieldInterp* field;
  Frame frame;
  double sqrt_w;
  template <class T>
  bool operator()(const T* a, const T* b, T* res) const {
    const T mid[2] = {(a[0] + b[0]) * T(0.5), (a[1] + b[1]) * T(0.5)};
    T r, c, f[2];
    frame.toGrid(mid, &r, &c);
    field->Evaluate(r, c, f);
    const T dx = b[0] - a[0], dy = b[1] - a[1];
    const T len = ceres::sqrt(dx * dx + dy * dy + T(1e-12));
    const T m = ceres::sqrt(f[0] * f[0] + f[1] * f[1] + T(1e-12));
    res[0] = T(sqrt_w) * (m * dx / len - f[0]);
    res[1] = T(sqrt_w) * (m * dy / len - f[1]);
    return true;
  }
};

struct Curvature {
  double sqrt_w_over_ds2;
  template <class T>
  bool operator()(const T* a, const T* b, const T* c, T* res) const {
    res[0] = T(sqrt_w_over_ds2) * (a[0] - T(2) * b[0] + c[0]);
    res[1] = T(sqrt_w_over_ds2) * (a[1] - T(2) * b[1] + c[1]);
    return true;
  }
};

struct Spacing {
  double ds, sqrt_w;
  template <class T>
  bool operator()(const T* a, const T* b, T* res) const {
    const T dx = b[0] - a[0], dy = b[1] - a[1];
    res[0] = T(sqrt_w) * (ceres::sqrt(dx * dx + dy * dy + T(1e-12)) - T(ds));
    return true;
  }
};

struct StartHeading {
  double hx, hy, sqrt_w;
  template <class T>
  bool operator()(const T* a, const T* b, T* res) const {
    res[0] = T(sqrt_w) * (T(hx) * (b[1] - a[1]) - T(hy) * (b[0] - a[0]));
    return true;
  }
};

struct Clearance {
  const DistInterp* dist;
  Frame frame;
  double safety_m, sqrt_w;
  template <class T>
  bool operator()(const T* p, T* res) const {
    T r, c, d;
    frame.toGrid(p, &r, &c);
    dist->Evaluate(r, c, &d);
    res[0] = d < T(safety_m) ? T(sqrt_w) * (T(safety_m) - d) : T(0);
    return true;
  }
};

// Sum of squared second differences / ds^4 times ds: a discrete integral of curvature^2.
double curvatureCost(const orfield::core::Path& path, double ds) {
  const orfield::core::Path p = orfield::core::resampleByArcLength(path, ds);
  double sum = 0.0;
  for (std::size_t i = 1; i + 1 < p.size(); ++i) {
    sum += (p.points[i - 1] - 2.0 * p.points[i] + p.points[i + 1]).squaredNorm() / (ds * ds * ds);
  }
  return sum;
}

// The path resampled every ds as the optimiser's waypoints.
std::vector<std::array<double, 2>> waypointsAlong(const orfield::core::Path& path, double ds) {
  const orfield::core::Path init = orfield::core::resampleByArcLength(path, ds);
  std::vector<std::array<double, 2>> x(init.size());
  for (std::size_t i = 0; i < init.size(); ++i) x[i] = {init.points[i].x(), init.points[i].y()};
  return x;
}

// Distance to the nearest cell outside the free space, in metres (1 km where none is), and its
// bicubic interpolation for the Clearance residuals.
struct ObstacleDistance {
  orfield::core::Grid<float> metres;
  std::unique_ptr<DistGrid> grid;
  std::unique_ptr<DistInterp> interp;
  Frame frame;
};

// Only with an obstacle weight and a non-empty free space in the observation; else null.
std::unique_ptr<ObstacleDistance> obstacleDistance(const orfield::core::Observation* obs,
                                                   const Params& params) {
  if (!(params.obstacle_weight > 0.0 && obs != nullptr && obs->free_space &&
        !obs->free_space->empty())) {
    return nullptr;
  }
  auto d = std::make_unique<ObstacleDistance>();
  d->metres = orfield::observe::maskDistance(*obs->free_space);
  const double res = obs->free_space->geometry().resolution_m;
  for (float& v : d->metres.values()) v = std::isfinite(v) ? static_cast<float>(v * res) : 1e3f;
  const auto& fg = obs->free_space->geometry();
  d->grid = std::make_unique<DistGrid>(d->metres.data(), 0, fg.rows, 0, fg.cols);
  d->interp = std::make_unique<DistInterp>(*d->grid);
  d->frame = Frame{fg.front_m, fg.left_m, fg.resolution_m};
  return d;
}

// The residuals over the waypoints x: field alignment and spacing per segment, curvature per
// inner waypoint, the start heading, clearance per free waypoint (with an obstacle distance).
// The start waypoint is held constant.
void addResiduals(const FieldInterp& field_interp, const Frame& frame,
                  const ObstacleDistance* obstacles, const Eigen::Vector2d& start_heading,
                  const Params& params, std::vector<std::array<double, 2>>& x,
                  ceres::Problem* problem) {
  const double ds = params.spacing_m;
  const std::size_t n = x.size();
  for (std::size_t i = 0; i + 1 < n; ++i) {
    problem->AddResidualBlock(
        new ceres::AutoDiffCostFunction<FieldAlignment, 2, 2, 2>(
            new FieldAlignment{&field_interp, frame, std::sqrt(params.field_weight)}),
        nullptr, x[i].data(), x[i + 1].data());
    problem->AddResidualBlock(new ceres::AutoDiffCostFunction<Spacing, 1, 2, 2>(
                                  new Spacing{ds, std::sqrt(params.spacing_weight)}),
                              nullptr, x[i].data(), x[i + 1].data());
  }
  for (std::size_t i = 1; i + 1 < n; ++i) {
    problem->AddResidualBlock(new ceres::AutoDiffCostFunction<Curvature, 2, 2, 2, 2>(new Curvature{
                                  std::sqrt(params.curvature_weight / ds) / (ds * ds)}),
                              nullptr, x[i - 1].data(), x[i].data(), x[i + 1].data());
  }
  const Eigen::Vector2d& h = start_heading;
  problem->AddResidualBlock(new ceres::AutoDiffCostFunction<StartHeading, 1, 2, 2>(
                                new StartHeading{h.x(), h.y(), std::sqrt(params.heading_weight)}),
                            nullptr, x[0].data(), x[1].data());
  if (obstacles) {
    for (std::size_t i = 1; i < n; ++i) {
      problem->AddResidualBlock(new ceres::AutoDiffCostFunction<Clearance, 1, 2>(new Clearance{
                                    obstacles->interp.get(), obstacles->frame,
                                    params.safety_distance_m, std::sqrt(params.obstacle_weight)}),
                                nullptr, x[i].data());
    }
  }
  problem->SetParameterBlockConstant(x[0].data());
}

ceres::Solver::Summary solve(const Params& params, double time_left_ms, ceres::Problem* problem) {
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  options.max_num_iterations = params.max_iterations;
  options.max_solver_time_in_seconds = std::max(1e-4, time_left_ms / 1000.0);
  options.num_threads = 1;
  options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(options, problem, &summary);
  return summary;
}

// The base path's cost, kept for the comparison with the smoothed one.
struct BaseCost {
  double energy;  // field energy
  double total;   // energy + curvature_weight * curvature cost
};

// The smoothed path replaces the base path only when Ceres found a usable solution of lower
// energy + curvature cost; the debug energy and note say which was kept.
void keepCheaper(orfield::core::Path smoothed, const ceres::Solver::Summary& summary,
                 const orfield::plan::FieldEnergy& energy, const BaseCost& base,
                 const Params& params, orfield::plugin::PlanResult* result) {
  auto& debug = result->debug;
  const double new_energy = energy.path(smoothed);
  const double new_cost =
      new_energy + params.curvature_weight * curvatureCost(smoothed, params.spacing_m);
  debug.iterations = static_cast<int>(summary.iterations.size());
  char buffer[256];
  if (summary.IsSolutionUsable() && std::isfinite(new_cost) && new_cost < base.total) {
    result->path = std::move(smoothed);
    debug.energy = new_energy;
    std::snprintf(buffer, sizeof(buffer),
                  "ceres_smoothed: energy + curvature %.3f -> %.3f (energy %.3f -> %.3f)",
                  base.total, new_cost, base.energy, new_energy);
  } else {
    debug.energy = base.energy;
    std::snprintf(buffer, sizeof(buffer),
                  "ceres_smoothed: fell back to the base path (energy + curvature %.3f, "
                  "smoothed %.3f, ceres %s)",
                  base.total, new_cost, summary.IsSolutionUsable() ? "usable" : "failed");
  }
  debug.note = buffer;
}

class CeresSmoothedPlanner : public orfield::plugin::Planner {
 public:
  static constexpr double kBaseShare = 0.7;

  Status configure(const orfield::plugin::PluginContext& context) override {
    const YAML::Node& p = context.params;
    if (!p["base"]) {
      return orfield::core::invalidArgument("planners." + context.id +
                                            ".base is required (the id of the planner to smooth)");
    }
    params_.base = p["base"].as<std::string>();
    params_.spacing_m = p["spacing_m"].as<double>();
    params_.field_weight = p["field_weight"].as<double>();
    params_.curvature_weight = p["curvature_weight"].as<double>();
    params_.spacing_weight = p["spacing_weight"].as<double>();
    params_.heading_weight = p["heading_weight"].as<double>();
    params_.obstacle_weight = p["obstacle_weight"].as<double>();
    params_.safety_distance_m = p["safety_distance_m"].as<double>();
    params_.max_iterations = p["max_iterations"].as<int>();
    ORFIELD_RETURN_IF_ERROR(params_.validate().withContext("planners." + context.id));
    if (!context.planner) {
      return orfield::core::failedPrecondition("planners." + context.id +
                                               ": no access to other planners to find base '" +
                                               params_.base + "'");
    }
    auto base = context.planner(params_.base);
    if (!base) return base.status().withContext("planners." + context.id + ".base");
    base_ = base.value();
    if (!base_)
      return orfield::core::notFound("planners." + context.id + ".base: '" + params_.base +
                                     "' is null");
    return Status::ok();
  }

  Status plan(const orfield::plugin::PlanRequest& request,
              orfield::plugin::PlanResult* result) override {
    const auto t0 = std::chrono::steady_clock::now();
    auto elapsed_ms = [&] {
      return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
          .count();
    };
    if (result == nullptr) return orfield::core::invalidArgument("result must not be null");
    // The base gets most of the budget; the optimisation the rest.
    orfield::plugin::PlanRequest base_request = request;
    base_request.time_budget_ms = request.time_budget_ms * kBaseShare;
    ORFIELD_RETURN_IF_ERROR(
        base_->plan(base_request, result).withContext("base '" + params_.base + "'"));
    auto& debug = result->debug;
    const Status field_ok = orfield::plan::validatePlanningField(request.field);
    if (!field_ok.isOk() || result->path.size() < 2) {
      debug.note = "ceres_smoothed: kept the base path (" +
                   (field_ok.isOk() ? std::string("path too short") : field_ok.message()) + ")";
      debug.time_ms = elapsed_ms();
      return Status::ok();
    }
    const orfield::core::OrField& field = *request.field;
    const orfield::plan::FieldEnergy energy(field);
    const double ds = params_.spacing_m;
    const double base_energy = energy.path(result->path);
    const BaseCost base{base_energy,
                        base_energy + params_.curvature_weight * curvatureCost(result->path, ds)};
    std::vector<std::array<double, 2>> x = waypointsAlong(result->path, ds);
    if (x.size() < 3) {
      debug.note = "ceres_smoothed: kept the base path (fewer than 3 waypoints)";
      debug.time_ms = elapsed_ms();
      return Status::ok();
    }

    const orfield::core::GridGeometry& g = field.geometry();
    const Frame frame{g.front_m, g.left_m, g.resolution_m};
    const FieldGrid field_grid(reinterpret_cast<const float*>(field.vectors().data()), 0, g.rows, 0,
                               g.cols);
    const FieldInterp field_interp(field_grid);
    const std::unique_ptr<ObstacleDistance> obstacles =
        obstacleDistance(request.observation, params_);
    ceres::Problem::Options problem_options;
    problem_options.cost_function_ownership = ceres::TAKE_OWNERSHIP;
    ceres::Problem problem(problem_options);
    addResiduals(field_interp, frame, obstacles.get(), request.start.heading(), params_, x,
                 &problem);
    const ceres::Solver::Summary summary =
        solve(params_, request.time_budget_ms - elapsed_ms(), &problem);

    orfield::core::Path smoothed;
    smoothed.points.reserve(x.size());
    for (const auto& p : x) smoothed.points.emplace_back(p[0], p[1]);
    smoothed.points.front() = request.start.translation();
    keepCheaper(std::move(smoothed), summary, energy, base, params_, result);
    debug.time_ms = elapsed_ms();
    return Status::ok();
  }

 private:
  Params params_;
  std::shared_ptr<orfield::plugin::Planner> base_;
};

}  // namespace orfield_ceres_smoothed

ORFIELD_REGISTER_PLANNER(orfield_ceres_smoothed::CeresSmoothedPlanner, "ceres_smoothed",
                         "Wraps a planner by id and smooths its path with Ceres along the field");
