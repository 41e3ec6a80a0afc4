// orfield dataset merge: shard folders of `dataset build --shard` joined into one
// (dataset_shard.hpp).
#include <nlohmann/json.hpp>

#include <fstream>
#include <map>
#include <sstream>

#include "orfield/io/atomic_file.hpp"
#include "orfield/observe/dataset_shard.hpp"

namespace orfield::observe {
namespace {

namespace fs = std::filesystem;

core::Expected<nlohmann::json> readIndex(const fs::path& dir) {
  const fs::path file = dir / "index.json";
  std::ifstream in(file);
  if (!in) return core::notFound(file.string() + " is missing: not a dataset folder");
  try {
    nlohmann::json doc = nlohmann::json::parse(in);
    if (doc.value("format", "") != "orfield-sample-v1" || !doc.contains("samples") ||
        !doc["samples"].is_array()) {
      return core::parseError(file.string() + ": not an orfield-sample-v1 index");
    }
    return doc;
  } catch (const nlohmann::json::exception& e) {
    return core::parseError(file.string() + ": " + e.what());
  }
}

// The keys every shard must agree on (the whole build writes them once).
nlohmann::json gridOf(const nlohmann::json& doc) {
  return {{"sequence", doc.value("sequence", "")},
          {"rows", doc.value("rows", 0)},
          {"cols", doc.value("cols", 0)},
          {"resolution_m", doc.value("resolution_m", 0.0)}};
}

core::Status copySample(const fs::path& from_dir, const std::string& name, const fs::path& out) {
  for (const char* ext : {".bin", ".json"}) {
    const fs::path from = from_dir / (name + ext);
    std::error_code ec;
    if (!fs::exists(from, ec))
      return core::notFound(from_dir.string() + ": sample " + name + " is listed but " +
                            from.filename().string() + " is missing");
    fs::copy_file(from, out / (name + ext), fs::copy_options::overwrite_existing, ec);
    if (ec) return core::ioError("cannot copy " + from.string() + ": " + ec.message());
  }
  return core::Status::ok();
}

}  // namespace

core::Expected<DatasetSummary> mergeDatasets(const std::vector<fs::path>& shards,
                                             const fs::path& out) {
  if (shards.empty()) return core::invalidArgument("dataset merge: no folders given");
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) return core::ioError("cannot create " + out.string() + ": " + ec.message());
  nlohmann::json grid;
  std::map<std::string, nlohmann::json> samples;  // by name: sorted as the whole build
  for (const fs::path& dir : shards) {
    auto doc = readIndex(dir);
    if (!doc) return doc.status();
    if (grid.is_null()) grid = gridOf(*doc);
    if (gridOf(*doc) != grid) {
      return core::invalidArgument("dataset merge: " + dir.string() + " is of " +
                                   gridOf(*doc).dump() + ", the first folder of " + grid.dump());
    }
    for (const nlohmann::json& s : (*doc)["samples"]) {
      const std::string name = s.value("name", "");
      if (name.empty() || !samples.emplace(name, s).second) {
        return core::invalidArgument("dataset merge: sample '" + name + "' of " + dir.string() +
                                     (name.empty() ? " has no name" : " is in two folders"));
      }
      ORFIELD_RETURN_IF_ERROR(copySample(dir, name, out));
    }
  }
  DatasetSummary summary;
  nlohmann::json index = nlohmann::json::array();
  for (const auto& [name, s] : samples) {
    index.push_back(s);
    ++summary.samples;
    summary.with_route += s.value("has_route", false) ? 1 : 0;
  }
  nlohmann::json doc{{"format", "orfield-sample-v1"},
                     {"sequence", grid["sequence"]},
                     {"rows", grid["rows"]},
                     {"cols", grid["cols"]},
                     {"resolution_m", grid["resolution_m"]},
                     {"samples", index}};
  ORFIELD_RETURN_IF_ERROR(io::writeFileAtomic(out / "index.json", doc.dump(2) + "\n"));
  return summary;
}

}  // namespace orfield::observe
