// ORFIELD_REGISTER_FIELD_SOURCE / _PLANNER / _DRIVER: make a class a loadable plugin. Use exactly
// once per library, at global namespace scope, in a target built with orfield_add_plugin():
//
//   ORFIELD_REGISTER_PLANNER(my_ns::MyPlanner, "my_planner", "One line on what it does");
//
// The macro exports (Boost.DLL aliases) the manifest, with the ABI numbers, the build
// fingerprint and the schema embedded by orfield_add_plugin(), plus create/destroy functions that
// never throw. The class must be default-constructible and derive from the kind's interface.
#pragma once

#include <boost/dll/alias.hpp>
#include <exception>
#include <new>
#include <string>
#include <type_traits>

#include "orfield/plugin/build_fingerprint.hpp"
#include "orfield/plugin/detail/guarded.hpp"
#include "orfield/plugin/manifest.hpp"
#include "orfield/version.hpp"

namespace orfield::plugin::generated {
extern const char* const kPluginSchemaYaml;  // written by orfield_add_plugin() from SCHEMA
}  // namespace orfield::plugin::generated

#define ORFIELD_DETAIL_REGISTER(Class, Interface, Guard, kind_name, type_name, description_text)  \
  namespace orfield_plugin_registration {                                                         \
  static_assert(std::is_base_of_v<Interface, Class>, #Class " must derive from " #Interface);     \
  static_assert(std::is_default_constructible_v<Class>, #Class " must be default-constructible"); \
  static constexpr char kType[] = type_name;                                                      \
  static const OrfieldPluginManifest* manifest() {                                                \
    static const std::string fingerprint = ::orfield::plugin::localBuildFingerprint();            \
    static const OrfieldPluginManifest m{ORFIELD_ABI_MAJOR,                                       \
                                         ORFIELD_ABI_MINOR,                                       \
                                         ORFIELD_VERSION_STRING,                                  \
                                         kind_name,                                               \
                                         kType,                                                   \
                                         description_text,                                        \
                                         ::orfield::plugin::generated::kPluginSchemaYaml,         \
                                         fingerprint.c_str()};                                    \
    return &m;                                                                                    \
  }                                                                                               \
  static void* create(std::string* error) {                                                       \
    try {                                                                                         \
      Interface* object = new Guard<Class, kType>();                                              \
      return static_cast<void*>(object);                                                          \
    } catch (const std::exception& e) {                                                           \
      if (error) *error = std::string("constructor of '") + kType + "' threw: " + e.what();       \
    } catch (...) {                                                                               \
      if (error) *error = std::string("constructor of '") + kType + "' threw";                    \
    }                                                                                             \
    return nullptr;                                                                               \
  }                                                                                               \
  static void destroy(void* object) { delete static_cast<Interface*>(object); }                   \
  }                                                                                               \
  BOOST_DLL_ALIAS(orfield_plugin_registration::manifest, orfield_plugin_manifest)                 \
  BOOST_DLL_ALIAS(orfield_plugin_registration::create, orfield_plugin_create)                     \
  BOOST_DLL_ALIAS(orfield_plugin_registration::destroy, orfield_plugin_destroy)

#define ORFIELD_REGISTER_FIELD_SOURCE(Class, type_name, description)                     \
  ORFIELD_DETAIL_REGISTER(Class, ::orfield::plugin::FieldSource,                         \
                          ::orfield::plugin::detail::GuardedFieldSource, "field_source", \
                          type_name, description)

#define ORFIELD_REGISTER_PLANNER(Class, type_name, description)                            \
  ORFIELD_DETAIL_REGISTER(Class, ::orfield::plugin::Planner,                               \
                          ::orfield::plugin::detail::GuardedPlanner, "planner", type_name, \
                          description)

#define ORFIELD_REGISTER_DRIVER(Class, type_name, description)                           \
  ORFIELD_DETAIL_REGISTER(Class, ::orfield::plugin::Driver,                              \
                          ::orfield::plugin::detail::GuardedDriver, "driver", type_name, \
                          description)
