# The smallest complete orfield driver plugin. Works in-tree and as an outside project:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<orfield prefix>      (Release unless you say otherwise)
cmake_minimum_required(VERSION 3.25)
project(orfield_template_driver_plugin LANGUAGES CXX)

if(PROJECT_IS_TOP_LEVEL)
  # Built alone, default to Release like the installed orfield (a Debug plugin loads, with a
  # fingerprint warning on every CLI call, and plans many times slower).
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type (default Release)" FORCE)
  endif()
  find_package(orfield 0.1 REQUIRED)
  find_package(GTest REQUIRED)
  enable_testing()
endif()

orfield_add_plugin(template_driver SOURCES template_driver.cpp SCHEMA schema.yaml)

if(TARGET GTest::gtest_main)
  add_executable(template_driver_test template_driver_test.cpp)
  target_link_libraries(template_driver_test PRIVATE orfield::framework GTest::gtest_main)
  target_compile_definitions(template_driver_test PRIVATE
    TEMPLATE_DRIVER_PLUGIN_DIR="$<TARGET_FILE_DIR:orfield_plugin_template_driver>")
  add_dependencies(template_driver_test orfield_plugin_template_driver)
  add_test(NAME template_driver_test COMMAND template_driver_test)
endif()
