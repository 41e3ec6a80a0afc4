# The `field_rrt_star` planner (see README.md).
orfield_add_plugin(field_rrt_star SOURCES field_rrt_star_planner.cpp SCHEMA schema.yaml)

if(TARGET GTest::gtest_main)
  add_executable(field_rrt_star_planner_test field_rrt_star_planner_test.cpp)
  target_link_libraries(field_rrt_star_planner_test PRIVATE orfield::framework GTest::gtest_main)
  target_include_directories(field_rrt_star_planner_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_compile_definitions(field_rrt_star_planner_test PRIVATE
    PLANNER_PLUGIN_DIR="$<TARGET_FILE_DIR:orfield_plugin_field_rrt_star>")
  add_dependencies(field_rrt_star_planner_test orfield_plugin_field_rrt_star)
  if(COMMAND orfield_set_warnings)
    orfield_set_warnings(field_rrt_star_planner_test)
  endif()
  add_test(NAME field_rrt_star_planner_test COMMAND field_rrt_star_planner_test)
endif()
