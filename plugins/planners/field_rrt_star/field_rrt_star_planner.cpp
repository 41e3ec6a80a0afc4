// field_rrt_star: the paper's Field-RRT* as a plugin. Profile authors_exact runs
// orfield::plan::planAuthorsRrt (framework/src/plan/authors_rrt.cpp, the authors' planner to the
// letter); the others the own compact tree, orfield::plan::planFieldRrtStar (field_rrt_star.cpp).
#include "orfield/plan/authors_rrt.hpp"
#include "orfield/plan/field_rrt_star.hpp"
#include "orfield/plugin/register.hpp"

namespace orfield_field_rrt_star {

using orfield::core::Status;

class FieldRrtStarPlanner : public orfield::plugin::Planner {
 public:
  Status configure(const orfield::plugin::PluginContext& context) override {
    const YAML::Node& p = context.params;
    const std::string profile = p["profile"].as<std::string>();
    seed_ = context.seed;
    exact_ = profile == "authors_exact";
    if (exact_) return configureExact(context);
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
    return params_.validate().withContext("planners." + context.id);
  }

  Status plan(const orfield::plugin::PlanRequest& request,
              orfield::plugin::PlanResult* result) override {
    // The experiment seed and the request seed together pick the random sequence.
    orfield::plugin::PlanRequest seeded = request;
    seeded.seed = request.seed ^ (seed_ * 0x9E3779B97F4A7C15ull);
    if (exact_) return orfield::plan::planAuthorsRrt(seeded, exact_params_, result);
    return orfield::plan::planFieldRrtStar(seeded, params_, result);
  }

 private:
  // authors_exact: the authors' settings, with the exact_* switches (each one of their choices
  // that can be turned back to the own tree's, for the fidelity table in docs/fidelity.md).
  Status configureExact(const orfield::plugin::PluginContext& context) {
    const YAML::Node& p = context.params;
    const std::string where = "planners." + context.id;
    orfield::plan::AuthorsRrtParams& e = exact_params_;
    e.iterations = p["iterations"].as<int>();
    e.record_tree = p["record_tree"].as<bool>();
    e.downsample = p["exact_downsample"].as<bool>();
    e.same_cell_bonus = p["exact_same_cell_bonus"].as<bool>();
    e.targets_join_tree = p["exact_targets_join_tree"].as<bool>();
    e.root_cone_deg = p["exact_root_cone_deg"].as<double>();
    auto sampler = orfield::plan::parseAuthorsSampler(p["exact_sampler"].as<std::string>());
    if (!sampler) return sampler.status().withContext(where + ".exact_sampler");
    e.sampler = *sampler;
    e.srand_seed = static_cast<std::uint32_t>(p["exact_srand_seed"].as<int>());
    auto cells = orfield::plan::parseAuthorsEdgeCells(p["exact_edge_cells"].as<std::string>());
    if (!cells) return cells.status().withContext(where + ".exact_edge_cells");
    e.edge_cells = *cells;
    return e.validate().withContext(where);
  }

  bool exact_ = false;
  orfield::plan::AuthorsRrtParams exact_params_;
  orfield::plan::FieldRrtStarParams params_;
  std::uint64_t seed_ = 0;
};

}  // namespace orfield_field_rrt_star

ORFIELD_REGISTER_PLANNER(orfield_field_rrt_star::FieldRrtStarPlanner, "field_rrt_star",
                         "Field-RRT*: RRT* by accumulated field energy with pseudo targets");
