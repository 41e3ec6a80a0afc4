# The `replay` driver (see README.md).
orfield_add_plugin(replay SOURCES replay_driver.cpp SCHEMA schema.yaml)

if(TARGET GTest::gtest_main)
  add_executable(replay_driver_test replay_driver_test.cpp)
  target_link_libraries(replay_driver_test PRIVATE orfield::framework GTest::gtest_main)
  target_compile_definitions(replay_driver_test PRIVATE
    REPLAY_PLUGIN_DIR="$<TARGET_FILE_DIR:orfield_plugin_replay>"
    ORFIELD_SHARED_DATA_DIR="${ORFIELD_SHARED_DATA_DIR}")
  add_dependencies(replay_driver_test orfield_plugin_replay)
  if(COMMAND orfield_set_warnings)
    orfield_set_warnings(replay_driver_test)
  endif()
  add_test(NAME replay_driver_test COMMAND replay_driver_test)
endif()
