# Plugins built wrong on purpose, each in its own folder, and the tests that the host refuses
# them with a clear message (or turns their exceptions into a Status).
set(_neg "${PROJECT_BINARY_DIR}/tests/negative_plugins")

# A shared library that exports no manifest.
add_library(orfield_plugin_no_manifest MODULE no_manifest.cpp)
set_target_properties(orfield_plugin_no_manifest PROPERTIES PREFIX ""
  LIBRARY_OUTPUT_DIRECTORY "${_neg}/no_manifest")

# A manifest from a future ABI major.
add_library(orfield_plugin_abi_major MODULE abi_major.cpp)
target_link_libraries(orfield_plugin_abi_major PRIVATE orfield::framework)
set_target_properties(orfield_plugin_abi_major PROPERTIES PREFIX ""
  LIBRARY_OUTPUT_DIRECTORY "${_neg}/abi_major")

# A correct plugin compiled with another Eigen alignment: a real ABI split.
orfield_add_plugin(fingerprint_mismatch NOT_BUNDLED SOURCES throwing_planner.cpp
                   SCHEMA empty_schema.yaml OUTPUT_DIRECTORY "${_neg}/fingerprint_mismatch")
target_compile_definitions(orfield_plugin_fingerprint_mismatch PRIVATE EIGEN_MAX_ALIGN_BYTES=32
                           NEG_TYPE="fingerprint_mismatch")

# Plugins that throw in their constructor and in plan().
orfield_add_plugin(throwing_factory NOT_BUNDLED SOURCES throwing_planner.cpp
                   SCHEMA empty_schema.yaml OUTPUT_DIRECTORY "${_neg}/throwing_factory")
target_compile_definitions(orfield_plugin_throwing_factory PRIVATE NEG_THROW_IN_CONSTRUCTOR
                           NEG_TYPE="throwing_factory")
orfield_add_plugin(throwing_call NOT_BUNDLED SOURCES throwing_planner.cpp
                   SCHEMA empty_schema.yaml OUTPUT_DIRECTORY "${_neg}/throwing_call")
target_compile_definitions(orfield_plugin_throwing_call PRIVATE NEG_TYPE="throwing_call")

orfield_add_test(negative_plugins_test SOURCES negative_plugins_test.cpp)
target_compile_definitions(negative_plugins_test PRIVATE ORFIELD_NEGATIVE_PLUGIN_DIR="${_neg}")
add_dependencies(negative_plugins_test orfield_plugin_no_manifest orfield_plugin_abi_major
                 orfield_plugin_fingerprint_mismatch orfield_plugin_throwing_factory
                 orfield_plugin_throwing_call)
