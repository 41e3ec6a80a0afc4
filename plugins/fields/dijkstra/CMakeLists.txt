# The `dijkstra` field source (see README.md).
orfield_add_plugin(dijkstra SOURCES dijkstra_field.cpp SCHEMA schema.yaml)

orfield_add_plugin_test(dijkstra dijkstra_field_test.cpp DIR_MACRO FIELD_PLUGIN_DIR)
