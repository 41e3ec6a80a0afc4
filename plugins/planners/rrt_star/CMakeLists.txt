# The `rrt_star` planner (see README.md): OMPL's RRT*, linked privately.
orfield_add_plugin(rrt_star SOURCES rrt_star_planner.cpp SCHEMA schema.yaml LINK ompl::ompl)

if(TARGET GTest::gtest_main)
  add_executable(rrt_star_planner_test rrt_star_planner_test.cpp)
  target_link_libraries(rrt_star_planner_test PRIVATE orfield::framework GTest::gtest_main)
  target_include_directories(rrt_star_planner_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_compile_definitions(rrt_star_planner_test PRIVATE
    PLANNER_PLUGIN_DIR="$<TARGET_FILE_DIR:orfield_plugin_rrt_star>")
  add_dependencies(rrt_star_planner_test orfield_plugin_rrt_star)
  if(COMMAND orfield_set_warnings)
    orfield_set_warnings(rrt_star_planner_test)
  endif()
  add_test(NAME rrt_star_planner_test COMMAND rrt_star_planner_test)
endif()
