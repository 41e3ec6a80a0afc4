# The `nearest` field source (see README.md).
orfield_add_plugin(nearest SOURCES nearest_field.cpp SCHEMA schema.yaml)

orfield_add_plugin_test(nearest nearest_field_test.cpp DIR_MACRO FIELD_PLUGIN_DIR)
