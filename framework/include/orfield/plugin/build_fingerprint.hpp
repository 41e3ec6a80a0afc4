// Build fingerprint: the facts about a binary's toolchain that decide whether a plugin and the
// host can share C++ objects (compiler, libstdc++ string ABI, Eigen version and alignment, Boost
// version, build type). The host compares its own fingerprint with the plugin's before loading.
#pragma once

#include <Eigen/Core>
#include <boost/version.hpp>
#include <map>
#include <string>
#include <vector>

#include "orfield/export.hpp"

namespace orfield::plugin {

// Internal linkage on purpose: every binary must report the flags *it* was compiled with, so the
// function may never be merged with the host's copy by the dynamic linker.
[[maybe_unused]] static std::string localBuildFingerprint() {
  std::string fp;
#if defined(__clang__)
  fp += "compiler=clang-" + std::to_string(__clang_major__) + "." +
        std::to_string(__clang_minor__) + "." + std::to_string(__clang_patchlevel__);
#elif defined(__GNUC__)
  fp += "compiler=gcc-" + std::to_string(__GNUC__) + "." + std::to_string(__GNUC_MINOR__) + "." +
        std::to_string(__GNUC_PATCHLEVEL__);
#else
  fp += "compiler=unknown";
#endif
#if defined(_GLIBCXX_USE_CXX11_ABI)
  fp += ";cxx11_abi=" + std::to_string(_GLIBCXX_USE_CXX11_ABI);
#else
  fp += ";cxx11_abi=none";
#endif
  fp += ";eigen=" + std::to_string(EIGEN_WORLD_VERSION) + "." +
        std::to_string(EIGEN_MAJOR_VERSION) + "." + std::to_string(EIGEN_MINOR_VERSION);
  fp += ";eigen_max_align_bytes=" + std::to_string(EIGEN_MAX_ALIGN_BYTES);
  fp += ";boost=" + std::to_string(BOOST_VERSION / 100000) + "." +
        std::to_string(BOOST_VERSION / 100 % 1000) + "." + std::to_string(BOOST_VERSION % 100);
#if defined(NDEBUG)
  fp += ";build=release";
#else
  fp += ";build=debug";
#endif
  return fp;
}

// key -> value of a "key=value;key=value" fingerprint.
ORFIELD_API std::map<std::string, std::string> parseFingerprint(const std::string& fingerprint);

// The host's own fingerprint (compiled into the framework library).
ORFIELD_API const std::string& hostBuildFingerprint();

struct FingerprintComparison {
  std::vector<std::string> conflicts;  // differences that break the ABI: refuse the plugin
  std::vector<std::string> warnings;   // differences that are safe (e.g. debug vs release)
};

// Compares two fingerprints key by key; each entry reads "key: host X, plugin Y".
ORFIELD_API FingerprintComparison compareFingerprints(const std::string& host,
                                                      const std::string& plugin);

}  // namespace orfield::plugin
