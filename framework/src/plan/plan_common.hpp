// Private helpers shared by the planners' implementations: request checks and the clock.
#pragma once

#include <chrono>
#include <cmath>
#include <random>
#include <string>

#include "orfield/plan/field_energy.hpp"
#include "orfield/plugin/planner.hpp"

namespace orfield::plan::detail {

// Uniform in [0, 1) from the top 53 bits of a draw.
inline double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

// OK when lo <= v <= hi (NaN fails), else an error naming the parameter and the range.
inline core::Status checkRange(const char* name, double v, double lo, double hi) {
  if (v >= lo && v <= hi) return core::Status::ok();
  return core::invalidArgument(std::string(name) + " = " + std::to_string(v) + " must be in [" +
                               std::to_string(lo) + ", " + std::to_string(hi) + "]");
}

class Stopwatch {
 public:
  Stopwatch() : t0_(std::chrono::steady_clock::now()) {}
  double ms() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0_)
        .count();
  }

 private:
  std::chrono::steady_clock::time_point t0_;
};

// Checks the result pointer, the start pose, the budget and (when needs_field) the field.
// On a bad request fills result->debug.status and returns the error.
inline core::Status checkRequest(const plugin::PlanRequest& request, plugin::PlanResult* result,
                                 bool needs_field) {
  if (result == nullptr) return core::invalidArgument("plan(): result must not be null");
  result->path.points.clear();
  result->debug = plugin::PlanDebug{};
  const core::Pose2& s = request.start;
  if (!std::isfinite(s.x) || !std::isfinite(s.y) || !std::isfinite(s.yaw)) {
    result->debug.status = plugin::PlanStatus::kInvalidStart;
    return core::invalidArgument("start pose (" + std::to_string(s.x) + ", " + std::to_string(s.y) +
                                 ", " + std::to_string(s.yaw) + ") is not finite");
  }
  if (!(request.time_budget_ms > 0.0)) {
    result->debug.status = plugin::PlanStatus::kInvalidInput;
    return core::invalidArgument("time_budget_ms = " + std::to_string(request.time_budget_ms) +
                                 " must be > 0");
  }
  if (needs_field) {
    const core::Status st = validatePlanningField(request.field);
    if (!st.isOk()) {
      result->debug.status = plugin::PlanStatus::kInvalidInput;
      return st;
    }
  }
  return core::Status::ok();
}

// The observation's free space when it matches the field's grid, else null.
inline const core::Grid<std::uint8_t>* matchingFreeSpace(const plugin::PlanRequest& request) {
  if (request.observation == nullptr || !request.observation->free_space) return nullptr;
  const auto& free = *request.observation->free_space;
  if (request.field == nullptr || !(free.geometry() == request.field->geometry())) return nullptr;
  return &free;
}

}  // namespace orfield::plan::detail
