#include "orfield/pipeline/tools/plugin_check.hpp"

#include <cmath>
#include <limits>

#include "orfield/config/yaml_util.hpp"
#include "orfield/pipeline/tools/synthetic_scene.hpp"
#include "orfield/plan/field_energy.hpp"
#include "orfield/plan/synthetic_fields.hpp"
#include "orfield/plugin/driver.hpp"
#include "orfield/plugin/field_source.hpp"
#include "orfield/plugin/planner.hpp"

namespace orfield::pipeline {
namespace {

using core::Status;

struct Checks {
  std::vector<CheckOutcome>* out;
  bool add(const std::string& name, bool passed, const std::string& detail = "") {
    out->push_back({name, passed, passed ? "" : detail});
    return passed;
  }
};

std::string str(const Eigen::Vector2d& p) {
  return "(" + std::to_string(p.x()) + ", " + std::to_string(p.y()) + ")";
}

const core::GridGeometry kGrid = core::GridGeometry::centred(0.16, 400, 400);

void checkFieldSource(plugin::FieldSource& source, Checks& c) {
  const core::Observation obs = straightRoadObservation(kGrid);
  core::OrField field;
  const Status st = source.compute(obs, &field);
  if (!c.add("computes a field on the straight road", st.isOk(), st.toString())) return;
  c.add("the field lies on the observation's grid", field.geometry() == obs.geometry,
        "the field's grid differs from the observation's 400 x 400 at 0.16 m");
  const Status valid = field.validate();
  c.add("the field is valid (finite, length <= 1)", valid.isOk(), valid.toString());
  bool forward = true;
  std::string detail;
  for (double x : {2.0, 8.0, 15.0}) {
    if (!obs.geometry.contains(obs.geometry.cellOf({x, 0.5}))) continue;
    const Eigen::Vector2f v = field.at(obs.geometry.cellOf({x, 0.5}));
    if (!(v.x() > 0.5f)) {
      forward = false;
      detail += "at x = " + std::to_string(x) + " m the field is (" + std::to_string(v.x()) + ", " +
                std::to_string(v.y()) + "); ";
    }
  }
  c.add("the field points along the road ahead (x > 0.5 at 2, 8, 15 m)", forward, detail);
  core::OrField again;
  const bool same =
      source.compute(obs, &again).isOk() && again.vectors().values() == field.vectors().values();
  c.add("the same observation gives the same field", same, "the second field differs");
  const core::Observation other =
      straightRoadObservation(core::GridGeometry::centred(0.32, 120, 90));
  core::OrField moved;
  const Status st2 = source.compute(other, &moved);
  const bool follows = st2.isOk() && moved.geometry() == other.geometry;
  const bool refuses = !st2.isOk() && st2.message().find("120 x 90") != std::string::npos;
  c.add("another grid (120 x 90 at 0.32 m) is followed, or refused naming it", follows || refuses,
        st2.isOk() ? "the field is not on the 120 x 90 grid" : st2.toString());
}

plugin::PlanRequest requestOn(const core::Observation& obs, const core::OrField& field,
                              double budget_ms) {
  plugin::PlanRequest r;
  r.observation = &obs;
  r.field = &field;
  r.time_budget_ms = budget_ms;
  r.seed = 42;
  return r;
}

void checkStraightPath(const plugin::PlanResult& r, const core::OrField& field, Checks& c) {
  const auto& pts = r.path.points;
  if (!c.add("the path has at least two points", pts.size() >= 2,
             std::to_string(pts.size()) + " point(s)"))
    return;
  c.add("the path starts at the ego (0, 0)", pts.front().norm() < 1e-9,
        "starts at " + str(pts.front()));
  c.add("the path ends more than 15 m ahead", pts.back().x() > 15.0, "ends at " + str(pts.back()));
  bool near = true;
  for (const auto& p : pts) near = near && std::abs(p.y()) < 4.5;
  c.add("the path stays within 4.5 m of the road's centre", near, "a point leaves |y| < 4.5 m");
  const double energy = plan::FieldEnergy(field).path(r.path);
  c.add(
      "debug.energy is the field energy along the path (plan::FieldEnergy(field).path(path)), "
      "or NaN (no energy claimed)",
      std::isnan(r.debug.energy) || std::abs(r.debug.energy - energy) <= 1e-6,
      "reported " + std::to_string(r.debug.energy) + ", computed " + std::to_string(energy));
}

void checkBadFields(plugin::Planner& planner, const core::Observation& obs,
                    const core::OrField& good, Checks& c) {
  core::OrField nan_field = good;
  nan_field.at({120, 200}) = {std::numeric_limits<float>::quiet_NaN(), 0.f};
  const std::vector<core::OrField> bad = {core::OrField(), nan_field, core::OrField(obs.geometry)};
  const char* names[] = {"an empty field", "a field with a NaN", "a zero field"};
  for (std::size_t i = 0; i < bad.size(); ++i) {
    plugin::PlanResult r;
    const Status st = planner.plan(requestOn(obs, bad[i], 2000.0), &r);
    const bool fine = st.isOk() ? !r.path.empty()
                                : st.code() != core::StatusCode::kInternal && !st.message().empty();
    c.add(std::string(names[i]) + " gives a path or a clear Status (never kInternal)", fine,
          st.isOk() ? "ok with an empty path" : st.toString());
  }
}

void checkPlanner(plugin::Planner& planner, Checks& c) {
  const core::Observation obs = straightRoadObservation(kGrid);
  const core::OrField field = plan::straightCorridorField(obs.geometry);
  plugin::PlanResult a, b;
  const Status st = planner.plan(requestOn(obs, field, 2000.0), &a);
  if (!c.add("plans on the straight road", st.isOk(), st.toString())) return;
  checkStraightPath(a, field, c);
  const bool same =
      planner.plan(requestOn(obs, field, 2000.0), &b).isOk() && a.path.points == b.path.points;
  c.add("the same seed gives the same path", same, "the second path differs");
  plugin::PlanResult quick;
  Status qs;
  const double ms =
      budgetMs([&] { qs = planner.plan(requestOn(obs, field, kPlannerBudgetMs), &quick); });
  const std::string budget = std::to_string(int(kPlannerBudgetMs));
  c.add("a " + budget + " ms budget returns a path within " + budget + " + " +
            std::to_string(int(kPlannerBudgetSlackMs)) + " ms (wall or CPU time)",
        qs.isOk() && !quick.path.empty() && ms < kPlannerBudgetMs + kPlannerBudgetSlackMs,
        qs.isOk() ? std::to_string(ms) + " ms, " + std::to_string(quick.path.size()) + " points"
                  : qs.toString());
  checkBadFields(planner, obs, field, c);
}

bool finitePose(const core::Pose3& pose) { return pose.matrix().allFinite(); }

void checkDriverFrames(plugin::Driver& driver, int max_frames, Checks& c) {
  std::vector<core::Frame> frames;
  Status last;
  while (static_cast<int>(frames.size()) < max_frames) {
    core::Frame f;
    last = driver.next(&f);
    if (!last.isOk()) break;
    frames.push_back(std::move(f));
  }
  if (!c.add("streams at least one frame", !frames.empty(), last.toString())) return;
  bool poses = true, stamps = true, routes = true;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    poses = poses && finitePose(frames[k].pose);
    if (k > 0) stamps = stamps && frames[k].stamp_s >= frames[k - 1].stamp_s;
    if (frames[k].route)
      for (const auto& p : frames[k].route->points) routes = routes && p.allFinite();
  }
  c.add("every pose is finite", poses, "a frame has a non-finite pose");
  c.add("stamps never decrease", stamps, "a stamp goes back in time");
  c.add("routes are finite", routes, "a route point is not finite");
  const bool ended =
      last.code() == core::StatusCode::kEndOfData || static_cast<int>(frames.size()) == max_frames;
  c.add("ends with kEndOfData (or streams on past " + std::to_string(max_frames) + " frames)",
        ended, last.toString());
  const Status seek = driver.seek(0);
  core::Frame first;
  const bool replays =
      seek.code() == core::StatusCode::kUnimplemented ||
      (seek.isOk() && driver.next(&first).isOk() && first.index == frames[0].index);
  c.add("seek(0) is kUnimplemented or replays the first frame", replays, seek.toString());
}

void checkDriver(plugin::Driver& driver, int max_frames, Checks& c) {
  checkDriverFrames(driver, max_frames, c);
  c.add("next(nullptr) is refused with a Status", !driver.next(nullptr).isOk(), "it returned ok");
  plugin::CycleReport report;
  const Status pub = driver.publish(report);
  c.add("publish() of an empty cycle answers with a Status (never kInternal)",
        pub.code() != core::StatusCode::kInternal, pub.toString());
}

// A wrapper's required `source:` (field sources) or `base:` (planners) defaults to a bundled
// plugin of its kind; ids resolve to a plugin of that type created with its defaults.
void resolveWrapped(plugin::PluginHost& host, const plugin::PluginInfo& info,
                    plugin::PluginContext* ctx) {
  const bool field = info.kind == plugin::PluginKind::kFieldSource;
  const char* key = field ? "source" : "base";
  const config::ParamSpec* spec = info.schema ? info.schema->find(key) : nullptr;
  if (spec == nullptr || info.kind == plugin::PluginKind::kDriver) return;
  if (!ctx->params[key]) ctx->params[key] = field ? "nearest" : "field_bezier";
  auto defaults = [&host](const std::string& type) {
    plugin::PluginContext c;
    c.id = c.type = type;
    auto found = host.find(type);
    c.params = found && found.value()->schema ? found.value()->schema->defaults()
                                              : YAML::Node(YAML::NodeType::Map);
    return c;
  };
  ctx->field_source =
      [&host,
       defaults](const std::string& type) -> core::Expected<std::shared_ptr<plugin::FieldSource>> {
    return host.createFieldSource(type, defaults(type));
  };
  ctx->planner = [&host, defaults](
                     const std::string& type) -> core::Expected<std::shared_ptr<plugin::Planner>> {
    return host.createPlanner(type, defaults(type));
  };
}

plugin::PluginContext contextFor(const plugin::PluginInfo& info, const std::string& type,
                                 const PluginCheckOptions& options) {
  plugin::PluginContext ctx;
  ctx.id = type;
  ctx.type = type;
  const YAML::Node defaults =
      info.schema ? info.schema->defaults() : YAML::Node(YAML::NodeType::Map);
  ctx.params = options.params && options.params.IsMap()
                   ? config::deepMerge(defaults, options.params)
                   : defaults;
  ctx.config_dir = options.config_dir;
  return ctx;
}

void checkCreated(plugin::PluginHost& host, const plugin::PluginInfo& info,
                  const plugin::PluginContext& ctx, const PluginCheckOptions& options, Checks& c) {
  const std::string name = "creates and configures with its defaults";
  auto fail = [&](const Status& st) { c.add(name, false, st.toString()); };
  if (info.kind == plugin::PluginKind::kFieldSource) {
    auto p = host.createFieldSource(info.type, ctx);
    if (!p) return fail(p.status());
    c.add(name, true);
    checkFieldSource(*p.value(), c);
  } else if (info.kind == plugin::PluginKind::kPlanner) {
    auto p = host.createPlanner(info.type, ctx);
    if (!p) return fail(p.status());
    c.add(name, true);
    checkPlanner(*p.value(), c);
  } else {
    auto p = host.createDriver(info.type, ctx);
    if (!p) return fail(p.status());
    c.add(name, true);
    checkDriver(*p.value(), options.max_frames, c);
  }
}

}  // namespace

int PluginCheckReport::failed() const {
  int n = 0;
  for (const CheckOutcome& o : checks) n += o.passed ? 0 : 1;
  return n;
}

core::Expected<PluginCheckReport> checkPlugin(plugin::PluginHost& host, const std::string& type,
                                              const PluginCheckOptions& options) {
  auto found = host.find(type);
  if (!found) return found.status();
  const plugin::PluginInfo& info = *found.value();
  PluginCheckReport report;
  report.type = type;
  report.kind = info.kind;
  Checks c{&report.checks};
  plugin::PluginContext ctx = contextFor(info, type, options);
  resolveWrapped(host, info, &ctx);
  if (info.schema) {
    const auto issues = info.schema->validate(ctx.params, "<defaults>", type, true);
    c.add("its defaults (and the given parameters) pass its own schema", issues.empty(),
          issues.empty() ? ""
                         : issues.front().toString() +
                               " (a required parameter: pass it with --param KEY=VALUE)");
    if (!issues.empty()) return report;
  }
  checkCreated(host, info, ctx, options, c);
  return report;
}

}  // namespace orfield::pipeline
