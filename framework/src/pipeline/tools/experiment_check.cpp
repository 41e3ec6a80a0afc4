#include "orfield/pipeline/tools/experiment_check.hpp"

#include <algorithm>
#include <filesystem>
#include <set>

#include "orfield/config/yaml_util.hpp"
#include "orfield/core/frame.hpp"
#include "orfield/sim/sim_config.hpp"

namespace fs = std::filesystem;

namespace orfield::pipeline {
namespace {

using config::ValidationIssue;

// One plugin block of the experiment with the YAML node it was read from (for file:line).
struct Block {
  const config::PluginSpec* spec;
  std::string path;  // "driver", "fields.<id>", "planners.<id>"
  YAML::Node node;   // the block as written (may be undefined when the file cannot be re-read)
};

std::vector<Block> blocksOf(const config::Experiment& e) {
  auto root = config::loadYamlFile(e.file);
  const YAML::Node doc = root ? *root : YAML::Node();
  auto section = [&](const char* name, const std::string& id) {
    if (!doc.IsMap() || !doc[name]) return YAML::Node();
    const YAML::Node s = doc[name];
    return id.empty() ? s : (s.IsMap() ? s[id] : YAML::Node());
  };
  std::vector<Block> blocks;
  if (e.driver) blocks.push_back({&*e.driver, "driver", section("driver", "")});
  for (const config::PluginSpec& s : e.fields)
    blocks.push_back({&s, "fields." + s.id, section("fields", s.id)});
  for (const config::PluginSpec& s : e.planners)
    blocks.push_back({&s, "planners." + s.id, section("planners", s.id)});
  return blocks;
}

// file:line:col of `key` inside the block (the block itself when the key is a default).
std::string whereOf(const Block& b, const std::string& key, const std::string& file) {
  if (b.node && b.node.IsMap() && b.node[key]) return config::locationOf(b.node[key], file);
  return b.spec->location;
}

std::string idsOf(const std::vector<config::PluginSpec>& specs) {
  std::string ids;
  for (const config::PluginSpec& s : specs) ids += (ids.empty() ? "" : ", ") + s.id;
  return ids.empty() ? "none" : ids;
}

void checkPaths(const Block& b, const config::ParamSchema& schema, const std::string& file,
                const fs::path& config_dir, std::vector<ValidationIssue>* issues) {
  for (const config::ParamSpec& p : schema.params) {
    const YAML::Node v = b.spec->params[p.name];
    if (!p.path || !v || !v.IsScalar() || v.Scalar().empty()) continue;
    std::error_code ec;
    if (fs::exists(v.Scalar(), ec)) continue;
    issues->push_back({whereOf(b, p.name, file), b.path + "." + p.name,
                       "'" + v.Scalar() + "' does not exist (a relative path is read from the " +
                           "experiment's folder " + config_dir.string() + ")"});
  }
}

void checkSimConfig(const Block& b, const std::string& file, std::vector<ValidationIssue>* issues) {
  if (b.spec->type != "sim") return;
  const YAML::Node v = b.spec->params["config"];
  if (!v || !v.IsScalar() || v.Scalar().empty() || !fs::exists(v.Scalar())) return;
  auto sim = sim::loadSimConfig(v.Scalar());
  if (!sim) {
    issues->push_back({whereOf(b, "config", file), b.path + ".config",
                       "not a valid sim config: " + sim.status().message()});
  }
}

// `source:` of a field source names a field id, `base:` of a planner a planner id.
void checkReference(const Block& b, const config::Experiment& e, const std::string& file,
                    std::vector<ValidationIssue>* issues) {
  const bool field = b.spec->kind == plugin::PluginKind::kFieldSource;
  const bool planner = b.spec->kind == plugin::PluginKind::kPlanner;
  const std::string key = field ? "source" : "base";
  const YAML::Node v = b.spec->params[key];
  if ((!field && !planner) || !v || !v.IsScalar()) return;
  const std::string id = v.Scalar();
  const bool found = field ? e.findField(id) != nullptr : e.findPlanner(id) != nullptr;
  const char* section = field ? "fields" : "planners";
  if (!found) {
    issues->push_back({whereOf(b, key, file), b.path + "." + key,
                       std::string(field ? "field" : "planner") + " id '" + id +
                           "' is not defined under " + section +
                           ": (defined: " + idsOf(field ? e.fields : e.planners) + ")"});
  } else if (id == b.spec->id) {
    issues->push_back({whereOf(b, key, file), b.path + "." + key,
                       "'" + id + "' names itself; it must name another id"});
  }
}

// `drive.scenes[i].sim` (orfield drive): each loads as a sim config (the loader checked that the
// file exists and stored it absolute).
void checkDriveScenes(const config::Experiment& e, std::vector<ValidationIssue>* issues) {
  const YAML::Node scenes = e.drive ? e.drive["scenes"] : YAML::Node();
  if (!scenes || !scenes.IsSequence()) return;
  auto root = config::loadYamlFile(e.file);
  const std::string file = e.file.string();
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    const YAML::Node sim = scenes[i]["sim"];
    if (!sim || !sim.IsScalar() || !fs::exists(sim.Scalar())) continue;
    auto loaded = sim::loadSimConfig(sim.Scalar());
    if (loaded) continue;
    YAML::Node at;
    if (root && root->IsMap() && (*root)["drive"] && (*root)["drive"]["scenes"])
      at = (*root)["drive"]["scenes"][i]["sim"];
    issues->push_back({at ? config::locationOf(at, file) : file,
                       "drive.scenes[" + std::to_string(i) + "].sim",
                       "not a valid sim config: " + loaded.status().message()});
  }
}

// "fields.X (file:l:c): message" (PluginSet's context) as an issue.
ValidationIssue issueOf(const std::string& message, const std::string& fallback_path) {
  for (const char* prefix : {"fields.", "planners."}) {
    if (message.rfind(prefix, 0) != 0) continue;
    const auto open = message.find(" (");
    const auto close = message.find("): ", open == std::string::npos ? 0 : open);
    if (open == std::string::npos || close == std::string::npos) break;
    return {message.substr(open + 2, close - open - 2), message.substr(0, open),
            message.substr(close + 3)};
  }
  return {"", fallback_path, message};
}

std::string faultedId(const ValidationIssue& issue) {
  const auto dot = issue.key_path.find('.');
  if (issue.key_path.rfind("driver", 0) == 0) return "driver";
  if (dot == std::string::npos) return "";
  const auto end = issue.key_path.find('.', dot + 1);
  return issue.key_path.substr(0, end);  // "fields.X" / "planners.Y"
}

// A wrapper whose `source:` / `base:` names a faulted id fails for that id's reason, already
// listed: it is faulted too (transitively).
void addFaultedWrappers(const config::Experiment& e, std::set<std::string>* faulted) {
  for (bool grew = true; grew;) {
    grew = false;
    for (const config::PluginSpec& s : e.fields) {
      const YAML::Node v = s.params["source"];
      if (v && v.IsScalar() && faulted->count("fields." + v.Scalar()))
        grew = faulted->insert("fields." + s.id).second || grew;
    }
    for (const config::PluginSpec& s : e.planners) {
      const YAML::Node v = s.params["base"];
      if (v && v.IsScalar() && faulted->count("planners." + v.Scalar()))
        grew = faulted->insert("planners." + s.id).second || grew;
    }
  }
}

}  // namespace

std::vector<ValidationIssue> checkReferencedFiles(const config::Experiment& experiment,
                                                  plugin::PluginHost& host) {
  std::vector<ValidationIssue> issues;
  const std::string file = experiment.file.string();
  const fs::path dir = fs::absolute(experiment.file).parent_path().lexically_normal();
  for (const Block& b : blocksOf(experiment)) {
    auto info = host.find(b.spec->type);
    if (!info || !info.value()->schema) continue;
    checkPaths(b, *info.value()->schema, file, dir, &issues);
    checkSimConfig(b, file, &issues);
    checkReference(b, experiment, file, &issues);
  }
  checkDriveScenes(experiment, &issues);
  return issues;
}

PairPlugins createPairPlugins(const config::Experiment& experiment, plugin::PluginHost& host,
                              const PairList& pairs,
                              const std::shared_ptr<spdlog::logger>& logger) {
  PairPlugins out;
  auto all = PluginSet::create(experiment, host, pairs, logger);
  if (all) {
    out.plugins = std::move(*all);
    return out;
  }
  std::set<std::string> seen;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    auto one = PluginSet::create(experiment, host, {pairs[i]}, logger);
    if (one || !seen.insert(one.status().message()).second) continue;
    out.issues.push_back(issueOf(one.status().message(), "ablation[" + std::to_string(i) + "]"));
  }
  if (out.issues.empty()) out.issues.push_back(issueOf(all.status().message(), "ablation"));
  return out;
}

std::vector<ValidationIssue> checkDriver(const config::Experiment& experiment,
                                         plugin::PluginHost& host,
                                         const std::shared_ptr<spdlog::logger>& logger) {
  if (!experiment.driver) return {};
  const std::string where = experiment.driver->location;
  auto driver = PluginSet::createDriver(experiment, host, logger);
  if (!driver) return {{where, "driver", driver.status().message()}};
  core::Frame frame;
  const core::Status st = driver.value()->next(&frame);
  if (st.code() == core::StatusCode::kEndOfData)
    return {{where, "driver", "streams no frame (" + st.message() + ")"}};
  if (!st.isOk()) return {{where, "driver", "its first frame: " + st.toString()}};
  if (!experiment.ablation.empty() && (!frame.route || frame.route->points.empty())) {
    return {
        {where, "driver",
         "its first frame carries no OSM route, which every field source and planner reads "
         "(replay: guidance_osm.txt in the sequence folder; `orfield osm register` makes one)"}};
  }
  return {};
}

std::vector<ValidationIssue> checkExperiment(const config::Experiment& experiment,
                                             plugin::PluginHost& host,
                                             const std::shared_ptr<spdlog::logger>& logger) {
  std::vector<ValidationIssue> issues = checkReferencedFiles(experiment, host);
  std::set<std::string> faulted;
  for (const ValidationIssue& i : issues) faulted.insert(faultedId(i));
  addFaultedWrappers(experiment, &faulted);
  if (!faulted.count("driver")) {
    auto driver = checkDriver(experiment, host, logger);
    issues.insert(issues.end(), driver.begin(), driver.end());
  }
  PairList pairs;
  for (const auto& [field, planner] : experiment.ablation) {
    if (!faulted.count("fields." + field) && !faulted.count("planners." + planner))
      pairs.emplace_back(field, planner);
  }
  auto created = createPairPlugins(experiment, host, pairs, logger);
  issues.insert(issues.end(), created.issues.begin(), created.issues.end());
  return issues;
}

}  // namespace orfield::pipeline
