# The `replay` driver (see README.md).
orfield_add_plugin(replay SOURCES replay_driver.cpp SCHEMA schema.yaml)

orfield_add_plugin_test(replay replay_driver_test.cpp DIR_MACRO REPLAY_PLUGIN_DIR)
