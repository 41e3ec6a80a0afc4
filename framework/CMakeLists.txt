# orfield::framework: core types, algorithms, I/O, config and the plugin host. Every plugin links
# it; its public headers are the plugin API.
configure_file(cmake/version.hpp.in "${PROJECT_BINARY_DIR}/generated/include/orfield/version.hpp"
               @ONLY)

add_library(orfield_framework SHARED
  src/core/status.cpp
  src/core/grid.cpp
  src/core/or_field.cpp
  src/core/pose.cpp
  src/core/path.cpp
  src/core/point_cloud.cpp
  src/plugin/plugin_kind.cpp
  src/plugin/build_fingerprint.cpp
  src/plugin/plugin_host.cpp
  src/config/yaml_util.cpp
  src/config/param_schema.cpp
  src/config/experiment.cpp
  src/log/logging.cpp
  src/log/ompl_bridge.cpp
  src/io/atomic_file.cpp
  src/pipeline/run_folder.cpp
  src/pipeline/dry_run.cpp
)
add_library(orfield::framework ALIAS orfield_framework)
set_target_properties(orfield_framework PROPERTIES
  OUTPUT_NAME orfield
  VERSION ${PROJECT_VERSION}
  SOVERSION ${ORFIELD_ABI_MAJOR})
target_include_directories(orfield_framework PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated/include>
  $<INSTALL_INTERFACE:include>)
# Boost.DLL with std::filesystem: no Boost.Filesystem in the plugin API.
target_compile_definitions(orfield_framework PUBLIC BOOST_DLL_USE_STD_FS)
target_link_libraries(orfield_framework
  PUBLIC Eigen3::Eigen Boost::headers spdlog::spdlog yaml-cpp
  PRIVATE ompl::ompl ${CMAKE_DL_LIBS})
orfield_set_warnings(orfield_framework)
