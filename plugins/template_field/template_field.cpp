// template_field: the smallest complete orfield field source. Every cell gets the same vector:
// the direction from the ego to the OSM route point `lookahead_m` ahead along the route window
// (ego frame), of length `strength`. Copy this folder to start a field source
// (docs/writing-a-plugin.md).
#include <cmath>
#include <cstddef>
#include <string>

#include "orfield/plugin/register.hpp"

namespace orfield_template_field {

using orfield::core::Status;

struct Params {
  double lookahead_m = 10.0;
  double strength = 1.0;

  Status validate() const {
    if (!(lookahead_m > 0.0))
      return orfield::core::invalidArgument("lookahead_m = " + std::to_string(lookahead_m) +
                                            " must be > 0");
    if (!(strength >= 0.0 && strength <= 1.0))
      return orfield::core::invalidArgument("strength = " + std::to_string(strength) +
                                            " must lie in [0, 1]");
    return Status::ok();
  }
};

class LookaheadField : public orfield::plugin::FieldSource {
 public:
  Status configure(const orfield::plugin::PluginContext& context) override {
    params_.lookahead_m = context.params["lookahead_m"].as<double>();
    params_.strength = context.params["strength"].as<double>();
    return params_.validate();
  }

  // The observation is read-only and shared by every plugin of the run; the field is ours to
  // fill, on the observation's grid (any size and resolution).
  Status compute(const orfield::core::Observation& observation,
                 orfield::core::OrField* field) override {
    if (field == nullptr) return orfield::core::invalidArgument("field must not be null");
    const auto& route = observation.route_window.points;
    if (route.size() < 2) {
      return orfield::core::failedPrecondition(
          "template_field: the observation has no route window (the frame carries no OSM route)");
    }
    const Eigen::Vector2d target = pointAhead(observation);
    if (!(target.norm() > 1e-9)) {
      return orfield::core::failedPrecondition("template_field: the route ends at the ego");
    }
    const Eigen::Vector2d dir = target.normalized() * params_.strength;
    *field = orfield::core::OrField::uniform(
        observation.geometry, {static_cast<float>(dir.x()), static_cast<float>(dir.y())});
    return Status::ok();
  }

 private:
  // The route window point lookahead_m of arc length past the point nearest to the ego (or the
  // window's last point).
  Eigen::Vector2d pointAhead(const orfield::core::Observation& observation) const {
    const auto& pts = observation.route_window.points;
    std::size_t i = 0;
    for (std::size_t k = 1; k < pts.size(); ++k) {
      if (pts[k].norm() < pts[i].norm()) i = k;
    }
    double travelled = 0.0;
    while (i + 1 < pts.size() && travelled < params_.lookahead_m) {
      travelled += (pts[i + 1] - pts[i]).norm();
      ++i;
    }
    return pts[i];
  }

  Params params_;
};

}  // namespace orfield_template_field

ORFIELD_REGISTER_FIELD_SOURCE(orfield_template_field::LookaheadField, "template_field",
                              "Uniform field towards the route point ahead: the smallest field "
                              "source plugin, to copy");
