# The `masked` field source (see README.md).
orfield_add_plugin(masked SOURCES masked_field.cpp SCHEMA schema.yaml)

orfield_add_plugin_test(masked masked_field_test.cpp DIR_MACRO FIELD_PLUGIN_DIR NEEDS gradient initial)
