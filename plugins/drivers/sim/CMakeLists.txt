# The `sim` driver (see README.md).
orfield_add_plugin(sim SOURCES sim_driver.cpp SCHEMA schema.yaml)

if(TARGET GTest::gtest_main)
  add_executable(sim_driver_test sim_driver_test.cpp)
  target_link_libraries(sim_driver_test PRIVATE orfield::framework GTest::gtest_main)
  target_compile_definitions(sim_driver_test PRIVATE
    SIM_PLUGIN_DIR="$<TARGET_FILE_DIR:orfield_plugin_sim>"
    ORFIELD_SHARED_DATA_DIR="${ORFIELD_SHARED_DATA_DIR}")
  add_dependencies(sim_driver_test orfield_plugin_sim)
  if(COMMAND orfield_set_warnings)
    orfield_set_warnings(sim_driver_test)
  endif()
  add_test(NAME sim_driver_test COMMAND sim_driver_test)
endif()
