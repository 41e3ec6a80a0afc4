#include "orfield/plugin/build_fingerprint.hpp"

#include <sstream>

namespace orfield::plugin {

std::map<std::string, std::string> parseFingerprint(const std::string& fingerprint) {
  std::map<std::string, std::string> out;
  std::stringstream ss(fingerprint);
  std::string item;
  while (std::getline(ss, item, ';')) {
    const auto eq = item.find('=');
    if (eq == std::string::npos) continue;
    out[item.substr(0, eq)] = item.substr(eq + 1);
  }
  return out;
}

const std::string& hostBuildFingerprint() {
  static const std::string fingerprint = localBuildFingerprint();
  return fingerprint;
}

namespace {

// "gcc-12.2.0" -> "gcc-12": the C++ ABI is stable across minor releases of one major.
std::string compilerMajor(const std::string& compiler) {
  const auto dot = compiler.find('.');
  return dot == std::string::npos ? compiler : compiler.substr(0, dot);
}

}  // namespace

FingerprintComparison compareFingerprints(const std::string& host, const std::string& plugin) {
  const auto h = parseFingerprint(host);
  const auto p = parseFingerprint(plugin);
  FingerprintComparison result;
  auto value = [](const std::map<std::string, std::string>& m, const std::string& key) {
    const auto it = m.find(key);
    return it == m.end() ? std::string("<missing>") : it->second;
  };
  for (const char* key : {"compiler", "cxx11_abi", "eigen", "eigen_max_align_bytes", "boost"}) {
    const std::string hv = value(h, key), pv = value(p, key);
    const bool same =
        std::string(key) == "compiler" ? compilerMajor(hv) == compilerMajor(pv) : hv == pv;
    if (!same)
      result.conflicts.push_back(std::string(key) + ": host " + hv + ", plugin " + pv);
    else if (hv != pv)
      result.warnings.push_back(std::string(key) + ": host " + hv + ", plugin " + pv);
  }
  if (value(h, "build") != value(p, "build")) {
    result.warnings.push_back("build: host " + value(h, "build") + ", plugin " + value(p, "build"));
  }
  return result;
}

}  // namespace orfield::plugin
