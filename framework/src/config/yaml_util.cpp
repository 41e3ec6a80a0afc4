#include "orfield/config/yaml_util.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <vector>

namespace orfield::config {

using core::Expected;
using core::Status;

namespace {

// Every key of every mapping must be a name: a scalar, written once. yaml-cpp keeps both entries
// of a repeated key (lookups find the first, emitters write both), so a repeated id would run one
// definition and record another: refuse it, naming both lines. A complex key (`? [a, b]`, `? {a:
// 1}`) or an empty one (`? `) names nothing a config can mean, and every reader converts keys to
// strings, so it is refused here, once, rather than thrown from deep inside a reader.
Status checkKeys(const YAML::Node& node, const std::string& origin) {
  if (node.IsSequence()) {
    for (const YAML::Node& item : node) ORFIELD_RETURN_IF_ERROR(checkKeys(item, origin));
  }
  if (!node.IsMap()) return Status::ok();
  std::vector<std::pair<std::string, YAML::Mark>> seen;
  for (const auto& kv : node) {
    const std::string line = std::to_string(kv.first.Mark().line + 1);
    if (!kv.first.IsScalar()) {
      const char* what = kv.first.IsMap()        ? "a mapping"
                         : kv.first.IsSequence() ? "a list"
                                                 : "empty";
      return core::parseError(origin + ":" + line + ": a key must be a name, this one is " + what);
    }
    const std::string key = kv.first.Scalar();
    for (const auto& [k, mark] : seen) {
      if (k != key) continue;
      return core::parseError(origin + ":" + line + ": duplicate key '" + key +
                              "' (first at line " + std::to_string(mark.line + 1) + ")");
    }
    seen.emplace_back(key, kv.first.Mark());
    ORFIELD_RETURN_IF_ERROR(checkKeys(kv.second, origin));
  }
  return Status::ok();
}

}  // namespace

Expected<YAML::Node> loadYamlString(const std::string& text, const std::string& origin) {
  try {
    YAML::Node node = YAML::Load(text);
    ORFIELD_RETURN_IF_ERROR(checkKeys(node, origin));
    return node;
  } catch (const YAML::Exception& e) {
    std::string where = origin;
    if (!e.mark.is_null()) {
      where += ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1);
    }
    return core::parseError(where + ": malformed YAML: " + e.msg);
  }
}

Expected<YAML::Node> loadYamlFile(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    return core::notFound("config file " + file.string() + " does not exist");
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) return core::ioError("cannot open " + file.string());
  std::stringstream ss;
  ss << in.rdbuf();
  auto node = loadYamlString(ss.str(), file.string());
  if (!node) return node;
  if (node->IsNull()) return core::parseError(file.string() + ": the file is empty");
  return node;
}

std::string locationOf(const YAML::Node& node, const std::string& file) {
  if (!node.IsDefined() || node.Mark().is_null()) return file;
  return file + ":" + std::to_string(node.Mark().line + 1) + ":" +
         std::to_string(node.Mark().column + 1);
}

YAML::Node deepMerge(const YAML::Node& base, const YAML::Node& overlay) {
  if (!overlay.IsDefined() || overlay.IsNull()) return YAML::Clone(base);
  if (!base.IsDefined() || !base.IsMap() || !overlay.IsMap()) return YAML::Clone(overlay);
  YAML::Node out = YAML::Clone(base);
  for (const auto& kv : overlay) {
    const std::string key = kv.first.as<std::string>();
    out[key] = deepMerge(base[key], kv.second);
  }
  return out;
}

std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

}  // namespace orfield::config
