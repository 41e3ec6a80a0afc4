#include "orfield/config/experiment.hpp"

#include <algorithm>
#include <regex>
#include <set>

#include "orfield/config/param_sets.hpp"
#include "orfield/config/yaml_util.hpp"
#include "orfield/log/logging.hpp"
#include "orfield/observe/observer.hpp"
#include "orfield/pipeline/settings/drive_settings.hpp"
#include "orfield/pipeline/settings/evaluation_settings.hpp"

namespace fs = std::filesystem;
using orfield::core::Expected;
using orfield::core::Status;

namespace orfield::config {

const PluginSpec* Experiment::findField(const std::string& id) const {
  for (const PluginSpec& s : fields) {
    if (s.id == id) return &s;
  }
  return nullptr;
}

std::string Experiment::methodName(const std::string& field, const std::string& planner) {
  return field == "none" ? planner : field + "/" + planner;
}

const PluginSpec* Experiment::findPlanner(const std::string& id) const {
  for (const PluginSpec& s : planners) {
    if (s.id == id) return &s;
  }
  return nullptr;
}

namespace {

const std::vector<std::string> kTopLevelKeys = {
    "name",     "description", "seed",        "plugin_paths", "driver", "fields",
    "planners", "ablation",    "observation", "evaluation",   "drive"};

class Loader {
 public:
  Loader(const fs::path& file, plugin::PluginHost& host)
      : file_(file), dir_(fs::absolute(file).parent_path().lexically_normal()), host_(host) {}

  Expected<Experiment> load() {
    auto root = loadYamlFile(file_);
    if (!root) return root.status();
    if (!root->IsMap()) {
      return core::invalidArgument(locationOf(*root, f()) + ": the experiment must be a YAML map");
    }
    exp_.file = file_;
    exp_.name = file_.stem().string();
    for (const auto& kv : *root) checkTopLevelKey(kv.first);
    readScalars(*root);
    readPluginPaths((*root)["plugin_paths"]);
    ORFIELD_RETURN_IF_ERROR(host_.scan());
    if (const YAML::Node d = (*root)["driver"]) {
      if (auto spec = readBlock("driver", d, plugin::PluginKind::kDriver)) {
        spec->id = "driver";
        exp_.driver = *spec;
      }
    }
    readSection((*root)["fields"], "fields", plugin::PluginKind::kFieldSource, exp_.fields);
    readSection((*root)["planners"], "planners", plugin::PluginKind::kPlanner, exp_.planners);
    readAblation((*root)["ablation"]);
    readSettings(*root);
    ORFIELD_RETURN_IF_ERROR(issuesToStatus(issues_).withContext(file_.string()));
    return exp_;
  }

 private:
  std::string f() const { return file_.string(); }
  void issue(const YAML::Node& at, const std::string& path, const std::string& message) {
    issues_.push_back({locationOf(at, f()), path, message});
  }

  void checkTopLevelKey(const YAML::Node& key) {
    const std::string name = key.as<std::string>();
    if (std::find(kTopLevelKeys.begin(), kTopLevelKeys.end(), name) != kTopLevelKeys.end()) return;
    std::string message = "unknown top-level key";
    for (const std::string& k : kTopLevelKeys) {
      if (editDistance(name, k) <= 2) message += " (did you mean '" + k + "'?)";
    }
    std::string known;
    for (const std::string& k : kTopLevelKeys) known += (known.empty() ? "" : ", ") + k;
    issue(key, name, message + "; known keys: " + known);
  }

  // `observation:` and `evaluation:` are validated here so that `config validate` reports them;
  // the runner reads them again from the stored nodes.
  void readSettings(const YAML::Node& root) {
    if (const YAML::Node obs = root["observation"]) {
      auto params = observe::ObserverParams::fromYaml(obs);
      if (!params) issue(obs, "observation", params.status().message());
      exp_.observation = YAML::Clone(obs);
    }
    if (const YAML::Node ev = root["evaluation"]) {
      auto settings = pipeline::EvaluationSettings::fromYaml(ev);
      if (!settings) issue(ev, "evaluation", settings.status().message());
      exp_.evaluation = YAML::Clone(ev);
    }
    if (const YAML::Node dr = root["drive"]) {
      auto settings = pipeline::DriveSettings::fromYaml(dr, dir_);
      if (!settings) issue(dr, "drive", settings.status().message());
      exp_.drive = YAML::Clone(dr);
      // The recorded config must re-run from any folder: scene paths become absolute.
      if (settings && exp_.drive["scenes"]) {
        for (std::size_t i = 0; i < settings->scenes.size(); ++i)
          exp_.drive["scenes"][i]["sim"] = settings->scenes[i].sim_config.string();
      }
    }
  }

  void readScalars(const YAML::Node& root) {
    try {
      if (root["name"]) exp_.name = root["name"].as<std::string>();
      if (root["description"]) exp_.description = root["description"].as<std::string>();
    } catch (const YAML::Exception&) {
      issue(root["name"], "name", "expected a string");
    }
    if (const YAML::Node seed = root["seed"]) {
      try {
        const long long v = seed.as<long long>();
        if (v < 0) throw YAML::Exception(seed.Mark(), "negative");
        exp_.seed = static_cast<std::uint64_t>(v);
      } catch (const YAML::Exception&) {
        issue(seed, "seed",
              "expected a non-negative integer, got '" +
                  (seed.IsScalar() ? seed.Scalar() : std::string("non-scalar")) + "'");
      }
    }
  }

  void readPluginPaths(const YAML::Node& paths) {
    if (!paths) return;
    if (!paths.IsSequence()) {
      issue(paths, "plugin_paths", "expected a list of directories");
      return;
    }
    for (std::size_t i = 0; i < paths.size(); ++i) {
      if (!paths[i].IsScalar()) {
        issue(paths[i], "plugin_paths[" + std::to_string(i) + "]", "expected a directory path");
        continue;
      }
      fs::path p = paths[i].as<std::string>();
      if (p.is_relative()) p = dir_ / p;
      exp_.plugin_paths.push_back(p.lexically_normal());
      host_.addSearchPath(p);
    }
  }

  std::optional<PluginSpec> readBlock(const std::string& path, const YAML::Node& block,
                                      plugin::PluginKind kind) {
    if (!block.IsMap()) {
      issue(block, path, "expected a map with 'plugin: <type>' and its parameters");
      return std::nullopt;
    }
    const YAML::Node type_node = block["plugin"];
    if (!type_node || !type_node.IsScalar()) {
      issue(block, path + ".plugin", "missing 'plugin: <type>' (see `orfield plugins list`)");
      return std::nullopt;
    }
    PluginSpec spec;
    spec.type = type_node.as<std::string>();
    spec.kind = kind;
    spec.location = locationOf(block, f());
    auto found = host_.find(spec.type);
    if (!found) {
      issue(type_node, path + ".plugin", found.status().message());
      return std::nullopt;
    }
    const plugin::PluginInfo* info = found.value();
    if (info->kind != kind) {
      issue(type_node, path + ".plugin",
            "plugin '" + spec.type + "' is a " + std::string(plugin::pluginKindName(info->kind)) +
                ", but this section needs a " + std::string(plugin::pluginKindName(kind)));
      return std::nullopt;
    }
    YAML::Node user(YAML::NodeType::Map);
    for (const auto& kv : block) {
      if (kv.first.as<std::string>() != "plugin") user[kv.first] = kv.second;
    }
    auto user_issues = info->schema->validate(user, f(), path, false);
    issues_.insert(issues_.end(), user_issues.begin(), user_issues.end());
    spec.params = deepMerge(info->schema->defaults(), user);
    applySets(*info, user, path, spec.params);
    resolvePaths(*info->schema, spec.params);
    for (const config::ParamSpec& p : info->schema->params) {
      if (p.required && !spec.params[p.name]) {
        issue(block, path + "." + p.name, "required parameter is missing (" + p.description + ")");
      }
    }
    return spec;
  }

  // What the chosen profile-like values set (the schema's `sets:`, param_sets.hpp), so that the
  // effective parameters are the ones that run.
  void applySets(const plugin::PluginInfo& info, const YAML::Node& user, const std::string& path,
                 YAML::Node& params) {
    auto sets = parseParamSets(info.schema_yaml, *info.schema, info.type + " schema");
    if (!sets) {
      issues_.push_back({f(), path, std::string(sets.status().message())});
      return;
    }
    auto found = applyParamSets(*sets, *info.schema, user, params, f(), path);
    issues_.insert(issues_.end(), found.begin(), found.end());
  }

  // Parameters marked `path: true` are stored absolute (relative ones name a file beside the
  // experiment), so that the recorded config.yaml of a run re-runs from any folder.
  void resolvePaths(const ParamSchema& schema, YAML::Node& params) const {
    for (const ParamSpec& p : schema.params) {
      const YAML::Node value = static_cast<const YAML::Node&>(params)[p.name];
      if (!p.path || !value || !value.IsScalar() || value.Scalar().empty()) continue;
      const fs::path given = value.Scalar();
      if (given.is_relative()) params[p.name] = (dir_ / given).lexically_normal().string();
    }
  }

  void readSection(const YAML::Node& section, const std::string& name, plugin::PluginKind kind,
                   std::vector<PluginSpec>& out) {
    if (!section) return;
    if (!section.IsMap()) {
      issue(section, name, "expected a map of id: {plugin: <type>, ...}");
      return;
    }
    static const std::regex id_pattern(R"([A-Za-z][A-Za-z0-9_.'+\-]*)");
    for (const auto& kv : section) {
      const std::string id = kv.first.as<std::string>();
      if (!std::regex_match(id, id_pattern)) {
        issue(kv.first, name + "." + id,
              "ids start with a letter and use letters, digits and _ . ' + - only");
        continue;
      }
      if (auto spec = readBlock(name + "." + id, kv.second, kind)) {
        spec->id = id;
        out.push_back(std::move(*spec));
      }
    }
  }

  void readAblation(const YAML::Node& node) {
    auto all = [&] {
      for (const PluginSpec& field : exp_.fields) {
        for (const PluginSpec& planner : exp_.planners)
          exp_.ablation.emplace_back(field.id, planner.id);
      }
    };
    if (!node || (node.IsScalar() && node.Scalar() == "all")) {
      all();
      return;
    }
    if (!node.IsSequence()) {
      issue(node, "ablation", "expected 'all' or a list of [field_id, planner_id] pairs");
      return;
    }
    std::set<std::pair<std::string, std::string>> seen;
    for (std::size_t i = 0; i < node.size(); ++i) {
      const YAML::Node pair = node[i];
      const std::string path = "ablation[" + std::to_string(i) + "]";
      if (!pair.IsSequence() || pair.size() != 2 || !pair[0].IsScalar() || !pair[1].IsScalar()) {
        issue(pair, path, "expected a pair [field_id, planner_id]");
        continue;
      }
      const std::string field = pair[0].as<std::string>(), planner = pair[1].as<std::string>();
      bool ok = true;
      if (field != "none" && !exp_.findField(field)) {
        issue(pair[0], path,
              "field id '" + field +
                  "' is not defined under fields: (or 'none' for a field-free "
                  "planner)");
        ok = false;
      }
      if (!exp_.findPlanner(planner)) {
        issue(pair[1], path, "planner id '" + planner + "' is not defined under planners:");
        ok = false;
      }
      if (ok && !seen.insert({field, planner}).second) {
        issue(pair, path, "pair [" + field + ", " + planner + "] is listed twice");
        ok = false;
      }
      if (ok) exp_.ablation.emplace_back(field, planner);
    }
  }

  fs::path file_;
  fs::path dir_;  // the experiment's folder, absolute: relative paths resolve against it
  plugin::PluginHost& host_;
  Experiment exp_;
  std::vector<ValidationIssue> issues_;
};

YAML::Node blockOf(const PluginSpec& spec) {
  YAML::Node node(YAML::NodeType::Map);
  node["plugin"] = spec.type;
  for (const auto& kv : spec.params) node[kv.first] = kv.second;
  return node;
}

}  // namespace

Expected<Experiment> loadExperiment(const fs::path& file, plugin::PluginHost& host) {
  return Loader(file, host).load();
}

YAML::Node effectiveConfig(const Experiment& e) {
  YAML::Node root(YAML::NodeType::Map);
  root["name"] = e.name;
  if (!e.description.empty()) root["description"] = e.description;
  root["seed"] = e.seed;
  if (!e.plugin_paths.empty()) {
    YAML::Node paths(YAML::NodeType::Sequence);
    for (const fs::path& p : e.plugin_paths) paths.push_back(p.string());
    root["plugin_paths"] = paths;
  }
  if (e.driver) root["driver"] = blockOf(*e.driver);
  YAML::Node fields(YAML::NodeType::Map), planners(YAML::NodeType::Map);
  for (const PluginSpec& s : e.fields) fields[s.id] = blockOf(s);
  for (const PluginSpec& s : e.planners) planners[s.id] = blockOf(s);
  root["fields"] = fields;
  root["planners"] = planners;
  YAML::Node ablation(YAML::NodeType::Sequence);
  for (const auto& [field, planner] : e.ablation) {
    YAML::Node pair(YAML::NodeType::Sequence);
    pair.SetStyle(YAML::EmitterStyle::Flow);
    pair.push_back(field);
    pair.push_back(planner);
    ablation.push_back(pair);
  }
  root["ablation"] = ablation;
  // The runner's settings with their defaults merged (as given where they do not parse: a loaded
  // experiment has validated them).
  auto observation = observe::ObserverParams::fromYaml(e.observation);
  root["observation"] = observation ? observation->toYaml() : YAML::Clone(e.observation);
  auto evaluation = pipeline::EvaluationSettings::fromYaml(e.evaluation);
  root["evaluation"] = evaluation ? evaluation->toYaml() : YAML::Clone(e.evaluation);
  if (e.drive && !e.drive.IsNull()) root["drive"] = YAML::Clone(e.drive);
  return root;
}

std::string effectiveConfigText(const Experiment& experiment) {
  YAML::Emitter out;
  out << effectiveConfig(experiment);
  return std::string("# effective configuration of ") + experiment.file.string() +
         " (plugin defaults merged)\n" + out.c_str() + "\n";
}

plugin::PluginContext makeContext(const Experiment& experiment, const PluginSpec& spec,
                                  const std::shared_ptr<spdlog::logger>& logger) {
  plugin::PluginContext ctx;
  ctx.id = spec.id;
  ctx.type = spec.type;
  ctx.params = YAML::Clone(spec.params);
  ctx.logger = logger ? log::childLogger(logger, spec.id) : nullptr;
  ctx.config_dir = experiment.file.parent_path();
  ctx.seed = experiment.seed;
  return ctx;
}

}  // namespace orfield::config
