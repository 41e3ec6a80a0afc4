# The conformance battery: one set of property tests run, by type string, against every plugin
# the build produces (generic checks in conformance_test.cpp, kind-specific ones in
# <kind>_conformance_test.cpp). A plugin added to plugins/ is covered without touching this file.
get_property(_types GLOBAL PROPERTY ORFIELD_PLUGIN_TYPES)
list(SORT _types)
string(JOIN "," _types_csv ${_types})
file(GLOB _conformance_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp")
orfield_add_test(conformance_test SOURCES ${_conformance_sources} conformance_util.cpp)
target_compile_definitions(conformance_test PRIVATE ORFIELD_BUILT_PLUGIN_TYPES="${_types_csv}")
target_include_directories(conformance_test PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
