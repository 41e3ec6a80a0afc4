# orfield_add_plugin(<type> SOURCES <src>... SCHEMA <schema.yaml> [LINK <target>...]
#                    [OUTPUT_DIRECTORY <dir>] [NOT_BUNDLED])
#
# NOT_BUNDLED keeps the plugin out of the conformance battery and `make install` lists (used by
# test plugins built wrong on purpose).
# Builds the orfield plugin <type> as a MODULE library named orfield_plugin_<type>.so. The
# parameter schema (YAML, with the defaults inside) is embedded into the library, so the manifest
# that the host reads before creating anything carries it. Used in-tree and, after
# find_package(orfield), by third-party projects: the same call works in both.

set(_ORFIELD_PLUGIN_CMAKE_DIR "${CMAKE_CURRENT_LIST_DIR}")

# orfield_register_runtime(<target>...): adds <target> to `orfield_runtime`, the in-tree custom
# target that `make demo` builds (the CLI, liborfield*, the bundled plugins; no tests or
# benchmarks). Does nothing outside the orfield tree (a third-party plugin project).
function(orfield_register_runtime)
  if(ORFIELD_IN_TREE AND TARGET orfield_runtime)
    add_dependencies(orfield_runtime ${ARGN})
  endif()
endfunction()

function(orfield_add_plugin type)
  cmake_parse_arguments(ARG "NOT_BUNDLED" "SCHEMA;OUTPUT_DIRECTORY" "SOURCES;LINK" ${ARGN})
  if(NOT type MATCHES "^[a-z][a-z0-9_]*$")
    message(FATAL_ERROR "orfield_add_plugin: type '${type}' must be snake_case ([a-z][a-z0-9_]*)")
  endif()
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "orfield_add_plugin(${type}): SOURCES is required")
  endif()
  if(NOT ARG_SCHEMA)
    message(FATAL_ERROR "orfield_add_plugin(${type}): SCHEMA <file.yaml> is required")
  endif()
  set(target orfield_plugin_${type})
  get_filename_component(schema_abs "${ARG_SCHEMA}" ABSOLUTE)
  if(NOT EXISTS "${schema_abs}")
    message(FATAL_ERROR "orfield_add_plugin(${type}): schema file ${schema_abs} does not exist")
  endif()
  file(READ "${schema_abs}" ORFIELD_SCHEMA_TEXT)
  set(ORFIELD_SCHEMA_FILE "${schema_abs}")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${schema_abs}")
  set(generated "${CMAKE_CURRENT_BINARY_DIR}/${target}_schema.cpp")
  configure_file("${_ORFIELD_PLUGIN_CMAKE_DIR}/plugin_schema.cpp.in" "${generated}" @ONLY)

  add_library(${target} MODULE ${ARG_SOURCES} "${generated}")
  target_link_libraries(${target} PRIVATE orfield::framework ${ARG_LINK})
  set_target_properties(${target} PROPERTIES
    PREFIX ""
    CXX_STANDARD 20
    CXX_STANDARD_REQUIRED ON
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    BUILD_RPATH "$ORIGIN/../..;$<TARGET_FILE_DIR:orfield::framework>"
    INSTALL_RPATH "$ORIGIN/../..")
  if(ARG_OUTPUT_DIRECTORY)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${ARG_OUTPUT_DIRECTORY}")
  elseif(DEFINED ORFIELD_PLUGIN_OUTPUT_DIR)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${ORFIELD_PLUGIN_OUTPUT_DIR}")
  endif()
  if(COMMAND orfield_set_warnings)
    orfield_set_warnings(${target})
  else()
    target_compile_options(${target} PRIVATE -Wall -Wextra)
  endif()
  if(ORFIELD_IN_TREE AND NOT ARG_NOT_BUNDLED)
    set_property(GLOBAL APPEND PROPERTY ORFIELD_PLUGIN_TYPES ${type})
    orfield_register_runtime(${target})
    if(NOT ORFIELD_SKIP_PLUGIN_INSTALL)
      install(TARGETS ${target} LIBRARY DESTINATION lib/orfield/plugins)
    endif()
  endif()
endfunction()

# orfield_install_plugin(<type>): installs a plugin where an installed orfield CLI finds it.
function(orfield_install_plugin type)
  install(TARGETS orfield_plugin_${type} LIBRARY DESTINATION lib/orfield/plugins)
endfunction()
