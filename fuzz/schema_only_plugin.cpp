// A schema-only plugin library for fuzz_experiment: the manifest of one in-tree plugin (its type,
// kind and real schema.yaml, embedded as orfield_add_plugin() does) without the plugin's code, so
// that config::loadExperiment validates every block of a fuzzed experiment against the schemas
// the shipped plugins declare. The fuzz build compiles none of the plugins themselves (they need
// OMPL, Ceres, LibTorch); creating an instance fails with a message saying so.
#include <boost/dll/alias.hpp>
#include <string>

#include "orfield/plugin/build_fingerprint.hpp"
#include "orfield/plugin/manifest.hpp"
#include "orfield/version.hpp"

namespace orfield::plugin::generated {
extern const char* const kPluginSchemaYaml;  // written by fuzz/CMakeLists.txt from the schema
}  // namespace orfield::plugin::generated

namespace orfield_fuzz_schema_only {

const OrfieldPluginManifest* manifest() {
  static const std::string fingerprint = ::orfield::plugin::localBuildFingerprint();
  static const OrfieldPluginManifest m{ORFIELD_ABI_MAJOR,
                                       ORFIELD_ABI_MINOR,
                                       ORFIELD_VERSION_STRING,
                                       ORFIELD_FUZZ_PLUGIN_KIND,
                                       ORFIELD_FUZZ_PLUGIN_TYPE,
                                       "schema only (fuzz_experiment)",
                                       ::orfield::plugin::generated::kPluginSchemaYaml,
                                       fingerprint.c_str()};
  return &m;
}

void* create(std::string* error) {
  if (error) *error = "schema-only plugin of the fuzz build: it cannot create instances";
  return nullptr;
}

void destroy(void*) {}

}  // namespace orfield_fuzz_schema_only

BOOST_DLL_ALIAS(orfield_fuzz_schema_only::manifest, orfield_plugin_manifest)
BOOST_DLL_ALIAS(orfield_fuzz_schema_only::create, orfield_plugin_create)
BOOST_DLL_ALIAS(orfield_fuzz_schema_only::destroy, orfield_plugin_destroy)
