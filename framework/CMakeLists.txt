# orfield::framework: core types, algorithms, I/O, config and the plugin host. Every plugin links
# it; its public headers are the plugin API.

# Each area of framework/src/ lists its own sources (and private dependencies) in
# src/<area>/sources.cmake, so that areas grow without touching each other's build files.
add_library(orfield_framework SHARED)
file(GLOB _orfield_area_files CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*/sources.cmake")
list(SORT _orfield_area_files)
foreach(_area_file IN LISTS _orfield_area_files)
  include("${_area_file}")
endforeach()
add_library(orfield::framework ALIAS orfield_framework)
set_target_properties(orfield_framework PROPERTIES
  OUTPUT_NAME orfield
  EXPORT_NAME framework
  VERSION ${PROJECT_VERSION}
  SOVERSION ${ORFIELD_ABI_MAJOR})
target_include_directories(orfield_framework PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated/include>
  $<INSTALL_INTERFACE:include>)
# Boost.DLL with std::filesystem: no Boost.Filesystem in the plugin API.
target_compile_definitions(orfield_framework PUBLIC BOOST_DLL_USE_STD_FS)
# Consumers of the installed package (plugins) must compile as C++20 too.
target_compile_features(orfield_framework PUBLIC cxx_std_20)
target_link_libraries(orfield_framework
  PUBLIC Eigen3::Eigen Boost::headers spdlog::spdlog yaml-cpp
  PRIVATE ${CMAKE_DL_LIBS})
orfield_set_warnings(orfield_framework)

# The learned field (LibTorch) is a library of its own: framework/src/learn/CMakeLists.txt.
find_package(Threads REQUIRED)
add_subdirectory(src/learn)
