# The smallest complete orfield plugin. Works in-tree and as an outside project:
#   cmake -S plugins/template -B build-template -DCMAKE_PREFIX_PATH=<orfield prefix>
cmake_minimum_required(VERSION 3.25)
project(orfield_template_plugin LANGUAGES CXX)

if(PROJECT_IS_TOP_LEVEL)
  find_package(orfield 0.1 REQUIRED)
  find_package(GTest REQUIRED)
  enable_testing()
endif()

orfield_add_plugin(template SOURCES template_planner.cpp SCHEMA schema.yaml)

if(TARGET GTest::gtest_main)
  add_executable(template_planner_test template_planner_test.cpp)
  target_link_libraries(template_planner_test PRIVATE orfield::framework GTest::gtest_main)
  target_compile_definitions(template_planner_test PRIVATE
    TEMPLATE_PLUGIN_DIR="$<TARGET_FILE_DIR:orfield_plugin_template>")
  add_dependencies(template_planner_test orfield_plugin_template)
  add_test(NAME template_planner_test COMMAND template_planner_test)
endif()
