// A plugin from a future ABI: its manifest says ABI major 999. The host must refuse it after
// reading only the two ABI fields.
#include <boost/dll/alias.hpp>

#include "orfield/plugin/manifest.hpp"

namespace {
const OrfieldPluginManifest* manifest() {
  static const OrfieldPluginManifest m{999,
                                       0,
                                       "99.0.0",
                                       "planner",
                                       "abi_major",
                                       "built against a future ABI",
                                       "parameters: {}",
                                       "compiler=x"};
  return &m;
}
}  // namespace

BOOST_DLL_ALIAS(manifest, orfield_plugin_manifest)
