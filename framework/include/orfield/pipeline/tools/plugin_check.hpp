// Plugin check (`orfield plugins check TYPE`): the conformance battery's behavioural checks run
// on one plugin found on the search path, so that a plugin outside the orfield tree is checked as
// the bundled ones are (tests/conformance/ runs the full battery in-tree). Per kind:
// * field source: a valid forward field on the synthetic straight road (pipeline/synthetic_scene),
//   on the observation's grid, the same field twice, another grid followed or refused naming both;
// * planner (on plan::straightCorridorField): a path from the ego along the road (ends > 15 m
//   ahead, stays within 4.5 m of its centre), debug.energy = plan::FieldEnergy(field).path(path)
//   or NaN (no energy claimed), the same seed gives the same path, the time budget respected
//   (kPlannerBudgetMs + kPlannerBudgetSlackMs), empty/NaN/zero fields answered with a Status
//   (never kInternal, never a throw);
// * driver: frames with finite poses and non-decreasing stamps, then kEndOfData (within
//   `max_frames`), a null frame refused, the optional seek(0) replays the first frame, the
//   optional publish() answers.
// The plugin is created with its schema's defaults merged under `params`. A wrapper's `source:`
// (field sources) or `base:` (planners) names a plugin type, created with its defaults (unset:
// nearest, field_bezier).
#pragma once

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include "orfield/core/expected.hpp"
#include "orfield/core/sanitizer.hpp"
#include "orfield/export.hpp"
#include "orfield/plugin/plugin_host.hpp"
#include "orfield/plugin/plugin_kind.hpp"

namespace orfield::pipeline {

// The planner's time-budget check: a plan with a kPlannerBudgetMs budget must return within
// kPlannerBudgetSlackMs more (wall or CPU time, the smaller): budgets are checked between
// iterations, not inside them, and a sanitized iteration is about three times as long.
inline constexpr double kPlannerBudgetMs = 3.0;
inline constexpr double kPlannerBudgetSlackMs = core::kAddressSanitizer ? 150.0 : 50.0;

// The time `call` took as a budget check judges it [ms]: the smaller of its wall time and the
// process CPU time. A loaded machine that preempts the call inflates only the wall time, so the
// check does not depend on an idle machine; a planner that works on in worker threads past its
// budget has CPU >= wall and is held to the wall clock.
template <class Call>
double budgetMs(Call&& call) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t cpu0 = std::clock();
  call();
  const double cpu_ms = 1000.0 * static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  const double wall_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return std::min(cpu_ms, wall_ms);
}

struct CheckOutcome {
  std::string name;  // what was checked, as a sentence
  bool passed = false;
  std::string detail;  // why it failed (empty when passed)
};

struct ORFIELD_API PluginCheckReport {
  std::string type;
  plugin::PluginKind kind = plugin::PluginKind::kPlanner;
  std::vector<CheckOutcome> checks;
  int failed() const;
};

struct PluginCheckOptions {
  YAML::Node params;                 // merged over the schema's defaults (null = defaults)
  std::filesystem::path config_dir;  // the context's config_dir (relative paths)
  int max_frames = 50;               // drivers: frames read at most
};

// Fails (kNotFound) when no plugin of that type is on the host's search path.
ORFIELD_API core::Expected<PluginCheckReport> checkPlugin(plugin::PluginHost& host,
                                                          const std::string& type,
                                                          const PluginCheckOptions& options);

}  // namespace orfield::pipeline
