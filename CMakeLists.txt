cmake_minimum_required(VERSION 3.25)
project(orfield VERSION 0.1.0 DESCRIPTION "OSM-guided planning with learned orientation fields"
        LANGUAGES CXX)

# Plugin ABI: a plugin built against another major is refused; minor additions are compatible
# (the host accepts plugins whose minor is <= its own).
set(ORFIELD_ABI_MAJOR 4)
set(ORFIELD_ABI_MINOR 0)

option(ORFIELD_WARNINGS_AS_ERRORS "Treat compiler warnings as errors (CI preset)" OFF)
option(ORFIELD_BUILD_TESTS "Build the test suite" ON)
option(ORFIELD_BUILD_BENCH "Build the benchmarks in bench/" ON)
option(ORFIELD_TESTS_PER_PROGRAM "One ctest test per GoogleTest program, not per TEST (asan preset)" OFF)
set(ORFIELD_TEST_GTEST_EXCLUDE "" CACHE STRING
    "With ORFIELD_TESTS_PER_PROGRAM: TESTs left out, a GoogleTest filter (A.B:C.*)")
set(ORFIELD_TEST_TIME_SCALE 1 CACHE STRING
    "Factor on the deadlines of the serve tests (asan preset: sanitized code is slower)")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# compile_commands.json: for clangd, clang-tidy and the native-CPU-flag check in tests/integration.
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(OrfieldCompilerOptions)
include(OrfieldDependencies)

# One output layout for the build tree and the install tree: bin/, lib/, lib/orfield/plugins/.
# The CLI finds its plugins at <exe>/../lib/orfield/plugins without any environment variable.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/lib")
set(ORFIELD_PLUGIN_INSTALL_DIR "lib/orfield/plugins")
set(ORFIELD_PLUGIN_OUTPUT_DIR "${PROJECT_BINARY_DIR}/${ORFIELD_PLUGIN_INSTALL_DIR}")
set(ORFIELD_IN_TREE ON)
# orfield_runtime: what the CLI needs to run (`make demo`); targets join it through
# orfield_register_runtime() (cmake/OrfieldPlugin.cmake), every bundled plugin included.
add_custom_target(orfield_runtime)
include(OrfieldPlugin)

# orfield/version.hpp (version, ABI numbers) for the framework, its plugins and the fuzz build.
configure_file(framework/cmake/version.hpp.in
               "${PROJECT_BINARY_DIR}/generated/include/orfield/version.hpp" @ONLY)

# The fuzz preset builds the libFuzzer targets in fuzz/ and nothing else (clang, no plugins).
option(ORFIELD_FUZZ "Build only the libFuzzer targets in fuzz/ (fuzz preset)" OFF)
if(ORFIELD_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()

if(ORFIELD_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
# Real KITTI/OSM data beside the repository; tests that need it (plugin tests included, so it is
# set before plugins/) skip when it is absent.
set(ORFIELD_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH
    "Real KITTI/OSM data; tests that need it skip when it is absent")

add_subdirectory(framework)
if(ORFIELD_BUILD_TESTS)
  add_subdirectory(tests/pch)  # the test programs' precompiled header, before the plugin tests
endif()
add_subdirectory(plugins)
add_subdirectory(apps)
if(ORFIELD_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(ORFIELD_BUILD_BENCH)
  add_subdirectory(bench)
endif()

include(OrfieldInstall)
