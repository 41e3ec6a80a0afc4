# The `initial` field source (see README.md).
orfield_add_plugin(initial SOURCES initial_field.cpp SCHEMA schema.yaml)

orfield_add_plugin_test(initial initial_field_test.cpp DIR_MACRO FIELD_PLUGIN_DIR)
