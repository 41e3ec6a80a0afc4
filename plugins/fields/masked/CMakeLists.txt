# The `masked` field source (see README.md).
orfield_add_plugin(masked SOURCES masked_field.cpp SCHEMA schema.yaml)

if(TARGET GTest::gtest_main)
  add_executable(masked_field_test masked_field_test.cpp)
  target_link_libraries(masked_field_test PRIVATE orfield::framework GTest::gtest_main)
  target_include_directories(masked_field_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_compile_definitions(masked_field_test PRIVATE
    FIELD_PLUGIN_DIR="$<TARGET_FILE_DIR:orfield_plugin_masked>")
  add_dependencies(masked_field_test orfield_plugin_masked orfield_plugin_gradient orfield_plugin_initial)
  if(COMMAND orfield_set_warnings)
    orfield_set_warnings(masked_field_test)
  endif()
  add_test(NAME masked_field_test COMMAND masked_field_test)
endif()
