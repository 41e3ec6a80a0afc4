// The plugin manifest: a plain C struct that every plugin library exports (through the
// ORFIELD_REGISTER_* macros) and that the host reads before it creates anything. Its first two
// fields never move, so that a plugin from any other ABI can still be identified and refused.
#pragma once

#include <cstdint>

extern "C" {

struct OrfieldPluginManifest {
  std::uint32_t abi_major;        // ORFIELD_ABI_MAJOR the plugin was built against
  std::uint32_t abi_minor;        // ORFIELD_ABI_MINOR the plugin was built against
  const char* framework_version;  // e.g. "0.1.0"
  const char* kind;               // "field_source" | "planner" | "driver"
  const char* type;               // the type name configs use, e.g. "field_rrt_star"
  const char* description;        // one line
  const char* schema_yaml;        // parameter schema with defaults (docs/config.md)
  const char* fingerprint;        // build fingerprint (build_fingerprint.hpp)
};

}  // extern "C"

namespace orfield::plugin {

// Exported (unmangled) names of the three entry points of a plugin library.
inline constexpr const char* kManifestSymbol = "orfield_plugin_manifest";
inline constexpr const char* kCreateSymbol = "orfield_plugin_create";
inline constexpr const char* kDestroySymbol = "orfield_plugin_destroy";

// Signatures. create returns the new object as a pointer to the kind's interface (FieldSource,
// Planner or Driver), or nullptr with *error set; it never throws.
using ManifestFn = const OrfieldPluginManifest*();
using CreateFn = void*(std::string* error);
using DestroyFn = void(void* object);

}  // namespace orfield::plugin
