# The `gradient` field source (see README.md).
orfield_add_plugin(gradient SOURCES gradient_field.cpp SCHEMA schema.yaml)

if(TARGET GTest::gtest_main)
  add_executable(gradient_field_test gradient_field_test.cpp)
  target_link_libraries(gradient_field_test PRIVATE orfield::framework GTest::gtest_main)
  target_include_directories(gradient_field_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_compile_definitions(gradient_field_test PRIVATE
    FIELD_PLUGIN_DIR="$<TARGET_FILE_DIR:orfield_plugin_gradient>")
  add_dependencies(gradient_field_test orfield_plugin_gradient)
  if(COMMAND orfield_set_warnings)
    orfield_set_warnings(gradient_field_test)
  endif()
  add_test(NAME gradient_field_test COMMAND gradient_field_test)
endif()
