#include "orfield/plan/field_energy.hpp"

#include <string>

namespace orfield::plan {

core::Status EnergyOptions::validate() const {
  if (!(obstacle_weight >= 0.0) || !std::isfinite(obstacle_weight)) {
    return core::invalidArgument("obstacle_weight = " + std::to_string(obstacle_weight) +
                                 " must be a finite value >= 0");
  }
  return core::Status::ok();
}

core::Status validatePlanningField(const core::OrField* field) {
  if (field == nullptr)
    return core::invalidArgument("planner needs an orientation field (got none)");
  if (field->empty()) return core::invalidArgument("orientation field is empty (0 cells)");
  ORFIELD_RETURN_IF_ERROR(field->geometry().validate().withContext("orientation field"));
  ORFIELD_RETURN_IF_ERROR(field->validate());
  for (const Eigen::Vector2f& v : field->vectors().values()) {
    if (v.squaredNorm() > 1e-12f) return core::Status::ok();
  }
  return core::invalidArgument(
      "orientation field is zero everywhere (no direction to follow): every path would have the "
      "same energy per cell");
}

}  // namespace orfield::plan
