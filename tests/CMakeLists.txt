# The test suite (ctest). Unit tests mirror framework/src/<area>/ in tests/unit/<area>/; each
# folder has a CMakeLists.txt that calls orfield_add_test(). Plugin tests sit in their plugin's
# folder. conformance/ runs one battery against every plugin the build produces.

# ORFIELD_SHARED_DATA_DIR (real KITTI/OSM data) is set by the top-level CMakeLists.txt.

# Every bundled plugin, so that tests which load plugins run after they are built.
get_property(ORFIELD_PLUGIN_TYPES GLOBAL PROPERTY ORFIELD_PLUGIN_TYPES)
add_custom_target(orfield_all_plugins)
foreach(_type IN LISTS ORFIELD_PLUGIN_TYPES)
  add_dependencies(orfield_all_plugins orfield_plugin_${_type})
endforeach()

# orfield_add_test(<name> SOURCES <file>... [LINK <target>...])
# A GoogleTest program linked with the framework; every TEST becomes one ctest test. Compile
# definitions give the plugin directory, the source tree and the shared data folder.
# With ORFIELD_TESTS_PER_PROGRAM (the asan preset) each program is one ctest test running all of
# its TESTs in one process, minus ORFIELD_TEST_GTEST_EXCLUDE (a GoogleTest negative filter): a
# sanitized process takes about 0.5 s to start (2.4 s for one conformance case), so starting 650
# of them would cost more than the tests.
function(orfield_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LINK" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE orfield::framework GTest::gtest_main GTest::gmock ${ARG_LINK})
  target_compile_definitions(${name} PRIVATE
    ORFIELD_PLUGIN_BUILD_DIR="${ORFIELD_PLUGIN_OUTPUT_DIR}"
    ORFIELD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ORFIELD_BINARY_DIR="${PROJECT_BINARY_DIR}"
    ORFIELD_SHARED_DATA_DIR="${ORFIELD_SHARED_DATA_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/tests/bin")
  add_dependencies(${name} orfield_all_plugins)
  orfield_set_warnings(${name})
  orfield_reuse_test_pch(${name})
  if(ORFIELD_TESTS_PER_PROGRAM)
    set(_filter "")
    if(ORFIELD_TEST_GTEST_EXCLUDE)
      set(_filter "--gtest_filter=-${ORFIELD_TEST_GTEST_EXCLUDE}")
    endif()
    add_test(NAME ${name} COMMAND ${name} ${_filter} WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
    set_tests_properties(${name} PROPERTIES TIMEOUT 1500)
  else()
    gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                         WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
  endif()
endfunction()

file(GLOB _orfield_unit_dirs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/unit/*/CMakeLists.txt")
list(SORT _orfield_unit_dirs)
foreach(_file IN LISTS _orfield_unit_dirs)
  get_filename_component(_dir "${_file}" DIRECTORY)
  add_subdirectory("${_dir}")
endforeach()

add_subdirectory(negative)
add_subdirectory(conformance)
add_subdirectory(integration)
add_subdirectory(cmake_export)
add_subdirectory(style)
