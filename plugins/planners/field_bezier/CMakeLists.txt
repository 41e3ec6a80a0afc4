# The `field_bezier` planner (see README.md).
orfield_add_plugin(field_bezier SOURCES field_bezier_planner.cpp SCHEMA schema.yaml)

if(TARGET GTest::gtest_main)
  add_executable(field_bezier_planner_test field_bezier_planner_test.cpp)
  target_link_libraries(field_bezier_planner_test PRIVATE orfield::framework GTest::gtest_main)
  target_include_directories(field_bezier_planner_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_compile_definitions(field_bezier_planner_test PRIVATE
    PLANNER_PLUGIN_DIR="$<TARGET_FILE_DIR:orfield_plugin_field_bezier>")
  add_dependencies(field_bezier_planner_test orfield_plugin_field_bezier)
  if(COMMAND orfield_set_warnings)
    orfield_set_warnings(field_bezier_planner_test)
  endif()
  add_test(NAME field_bezier_planner_test COMMAND field_bezier_planner_test)
endif()
