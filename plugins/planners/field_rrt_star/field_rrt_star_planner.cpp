// field_rrt_star: the paper's Field-RRT* as a plugin; the algorithm is
// orfield::plan::planFieldRrtStar (framework/src/plan/field_rrt_star.cpp).
#include "orfield/plan/field_rrt_star.hpp"
#include "orfield/plugin/register.hpp"

namespace orfield_field_rrt_star {

using orfield::core::Status;

class FieldRrtStarPlanner : public orfield::plugin::Planner {
 public:
  Status configure(const orfield::plugin::PluginContext& context) override {
    const YAML::Node& p = context.params;
    const std::string profile = p["profile"].as<std::string>();
    if (profile == "custom") {
      params_.radius_m = p["radius_m"].as<double>();
      params_.step_m = p["step_m"].as<double>();
      params_.neighbour_radius_m = p["neighbour_radius_m"].as<double>();
      params_.downsample = p["downsample"].as<bool>();
    } else {
      auto named = orfield::plan::fieldRrtStarProfile(profile);
      if (!named) return named.status().withContext("planners." + context.id + ".profile");
      params_ = *named;
    }
    params_.iterations = p["iterations"].as<int>();
    params_.root_cone_deg = p["root_cone_deg"].as<double>();
    params_.obstacle_weight = p["obstacle_weight"].as<double>();
    params_.target_phase_share = p["target_phase_share"].as<double>();
    params_.record_tree = p["record_tree"].as<bool>();
    seed_ = context.seed;
    return params_.validate().withContext("planners." + context.id);
  }

  Status plan(const orfield::plugin::PlanRequest& request,
              orfield::plugin::PlanResult* result) override {
    // The experiment seed and the request seed together pick the random sequence.
    orfield::plugin::PlanRequest seeded = request;
    seeded.seed = request.seed ^ (seed_ * 0x9E3779B97F4A7C15ull);
    return orfield::plan::planFieldRrtStar(seeded, params_, result);
  }

 private:
  orfield::plan::FieldRrtStarParams params_;
  std::uint64_t seed_ = 0;
};

}  // namespace orfield_field_rrt_star

ORFIELD_REGISTER_PLANNER(orfield_field_rrt_star::FieldRrtStarPlanner, "field_rrt_star",
                         "Field-RRT*: RRT* by accumulated field energy with pseudo targets");
