# The `gradient` field source (see README.md).
orfield_add_plugin(gradient SOURCES gradient_field.cpp SCHEMA schema.yaml)

orfield_add_plugin_test(gradient gradient_field_test.cpp DIR_MACRO FIELD_PLUGIN_DIR)
