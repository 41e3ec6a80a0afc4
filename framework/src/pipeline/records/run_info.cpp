#include "orfield/pipeline/records/run_info.hpp"

#include <fstream>
#include <nlohmann/json.hpp>

#include "orfield/io/atomic_file.hpp"

namespace orfield::pipeline {

core::Status writeRecordsRunFiles(const std::filesystem::path& dir, const std::string& name,
                                  const std::string& config_text,
                                  const std::vector<std::pair<std::string, std::string>>& pairs,
                                  const std::string& note) {
  ORFIELD_RETURN_IF_ERROR(io::writeFileAtomic(dir / "config.yaml", config_text));
  RunInfo info;
  info.name = name;
  info.metrics_enabled = false;
  info.pairs = pairs;
  info.notes.push_back(note);
  return writeRunInfo(dir, info);
}

core::Status writeRunInfo(const std::filesystem::path& dir, const RunInfo& info) {
  nlohmann::json j;
  j["name"] = info.name;
  j["metrics"] = info.metrics_enabled ? std::string(eval::metricDefinitionName(info.definition))
                                      : std::string("none");
  j["pairs"] = nlohmann::json::array();
  for (const auto& [f, p] : info.pairs) j["pairs"].push_back({f, p});
  j["notes"] = info.notes;
  j["source_revision"] = info.provenance.source_revision;
  j["framework_version"] = info.provenance.framework_version;
  j["plugins"] = nlohmann::json::array();
  for (const PluginLibraryRecord& r : info.provenance.plugins) {
    j["plugins"].push_back({{"type", r.type},
                            {"kind", r.kind},
                            {"library", r.library},
                            {"version", r.version},
                            {"fingerprint", r.fingerprint},
                            {"sha256", r.sha256}});
  }
  const RunSelection& sel = info.provenance.selection;
  j["selection"] = {{"frames", sel.frames}, {"only", sel.only}, {"shard", sel.shard}};
  if (!info.config_hashes.empty()) {
    j["config_hashes"] = nlohmann::json::array();
    for (const PairConfigHash& h : info.config_hashes) {
      j["config_hashes"].push_back({{"field", h.field},
                                    {"planner", h.planner},
                                    {"observation", h.observation},
                                    {"evaluation", h.evaluation},
                                    {"seed", h.seed}});
    }
  }
  return io::writeFileAtomic(dir / "run.json", j.dump(2) + "\n");
}

core::Expected<RunInfo> readRunInfo(const std::filesystem::path& dir) {
  const std::filesystem::path file = dir / "run.json";
  std::ifstream in(file);
  if (!in) return core::notFound(file.string() + ": missing (not an `orfield ablate` run folder?)");
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    RunInfo info;
    info.name = j.at("name").get<std::string>();
    const std::string m = j.at("metrics").get<std::string>();
    info.metrics_enabled = m != "none";
    if (info.metrics_enabled) {
      auto d = eval::parseMetricDefinition(m);
      if (!d) return d.status().withContext(file.string());
      info.definition = d.value();
    }
    for (const auto& p : j.at("pairs"))
      info.pairs.emplace_back(p.at(0).get<std::string>(), p.at(1).get<std::string>());
    info.notes = j.value("notes", std::vector<std::string>{});
    info.provenance.source_revision = j.value("source_revision", std::string());
    info.provenance.framework_version = j.value("framework_version", std::string());
    for (const auto& p : j.value("plugins", nlohmann::json::array())) {
      info.provenance.plugins.push_back({p.value("type", ""), p.value("kind", ""),
                                         p.value("library", ""), p.value("version", ""),
                                         p.value("fingerprint", ""), p.value("sha256", "")});
    }
    if (j.contains("selection")) {
      const auto& sel = j.at("selection");
      info.provenance.selection = {sel.at("frames").get<std::string>(),
                                   sel.at("only").get<std::vector<std::string>>(),
                                   sel.at("shard").get<std::string>()};
    }
    if (j.contains("config_hashes")) {
      for (const auto& h : j.at("config_hashes")) {
        info.config_hashes.push_back(
            {h.at("field").get<std::string>(), h.at("planner").get<std::string>(),
             h.at("observation").get<std::string>(), h.at("evaluation").get<std::string>(),
             h.at("seed").get<std::string>()});
      }
    }
    return info;
  } catch (const std::exception& e) {
    return core::parseError(file.string() + ": " + e.what());
  }
}

}  // namespace orfield::pipeline
