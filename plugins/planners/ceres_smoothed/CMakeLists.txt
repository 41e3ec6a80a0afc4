# The `ceres_smoothed` planner (see README.md): wraps a base planner, smooths with Ceres.
find_package(Ceres REQUIRED)
orfield_add_plugin(ceres_smoothed SOURCES ceres_smoothed_planner.cpp SCHEMA schema.yaml
                   LINK Ceres::ceres)

if(TARGET GTest::gtest_main)
  add_executable(ceres_smoothed_planner_test ceres_smoothed_planner_test.cpp)
  target_link_libraries(ceres_smoothed_planner_test PRIVATE orfield::framework GTest::gtest_main)
  target_include_directories(ceres_smoothed_planner_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_compile_definitions(ceres_smoothed_planner_test PRIVATE
    PLANNER_PLUGIN_DIR="$<TARGET_FILE_DIR:orfield_plugin_ceres_smoothed>")
  add_dependencies(ceres_smoothed_planner_test orfield_plugin_ceres_smoothed
                   orfield_plugin_field_bezier orfield_plugin_field_rrt_star)
  if(COMMAND orfield_set_warnings)
    orfield_set_warnings(ceres_smoothed_planner_test)
  endif()
  add_test(NAME ceres_smoothed_planner_test COMMAND ceres_smoothed_planner_test)
endif()
