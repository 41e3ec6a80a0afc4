# The `initial` field source (see README.md).
orfield_add_plugin(initial SOURCES initial_field.cpp SCHEMA schema.yaml)

if(TARGET GTest::gtest_main)
  add_executable(initial_field_test initial_field_test.cpp)
  target_link_libraries(initial_field_test PRIVATE orfield::framework GTest::gtest_main)
  target_include_directories(initial_field_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_compile_definitions(initial_field_test PRIVATE
    FIELD_PLUGIN_DIR="$<TARGET_FILE_DIR:orfield_plugin_initial>")
  add_dependencies(initial_field_test orfield_plugin_initial)
  if(COMMAND orfield_set_warnings)
    orfield_set_warnings(initial_field_test)
  endif()
  add_test(NAME initial_field_test COMMAND initial_field_test)
endif()
