# The `sim` driver (see README.md).
orfield_add_plugin(sim SOURCES sim_driver.cpp SCHEMA schema.yaml)

orfield_add_plugin_test(sim sim_driver_test.cpp DIR_MACRO SIM_PLUGIN_DIR)
