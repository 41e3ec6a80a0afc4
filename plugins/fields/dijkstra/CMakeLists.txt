# The `dijkstra` field source (see README.md).
orfield_add_plugin(dijkstra SOURCES dijkstra_field.cpp SCHEMA schema.yaml)

if(TARGET GTest::gtest_main)
  add_executable(dijkstra_field_test dijkstra_field_test.cpp)
  target_link_libraries(dijkstra_field_test PRIVATE orfield::framework GTest::gtest_main)
  target_include_directories(dijkstra_field_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_compile_definitions(dijkstra_field_test PRIVATE
    FIELD_PLUGIN_DIR="$<TARGET_FILE_DIR:orfield_plugin_dijkstra>")
  add_dependencies(dijkstra_field_test orfield_plugin_dijkstra)
  if(COMMAND orfield_set_warnings)
    orfield_set_warnings(dijkstra_field_test)
  endif()
  add_test(NAME dijkstra_field_test COMMAND dijkstra_field_test)
endif()
