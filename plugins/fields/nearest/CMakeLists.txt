# The `nearest` field source (see README.md).
orfield_add_plugin(nearest SOURCES nearest_field.cpp SCHEMA schema.yaml)

if(TARGET GTest::gtest_main)
  add_executable(nearest_field_test nearest_field_test.cpp)
  target_link_libraries(nearest_field_test PRIVATE orfield::framework GTest::gtest_main)
  target_include_directories(nearest_field_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_compile_definitions(nearest_field_test PRIVATE
    FIELD_PLUGIN_DIR="$<TARGET_FILE_DIR:orfield_plugin_nearest>")
  add_dependencies(nearest_field_test orfield_plugin_nearest)
  if(COMMAND orfield_set_warnings)
    orfield_set_warnings(nearest_field_test)
  endif()
  add_test(NAME nearest_field_test COMMAND nearest_field_test)
endif()
