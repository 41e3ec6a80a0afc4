# The `field_bezier` planner (see README.md).
orfield_add_plugin(field_bezier SOURCES field_bezier_planner.cpp SCHEMA schema.yaml)

orfield_add_plugin_test(field_bezier field_bezier_planner_test.cpp DIR_MACRO PLANNER_PLUGIN_DIR)
