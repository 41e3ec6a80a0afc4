# The `deep` field source (see README.md): links orfield::learn (LibTorch).
orfield_add_plugin(deep SOURCES deep_field.cpp SCHEMA schema.yaml LINK orfield::learn)

orfield_add_plugin_test(deep deep_field_test.cpp DIR_MACRO FIELD_PLUGIN_DIR LINK orfield::learn)
