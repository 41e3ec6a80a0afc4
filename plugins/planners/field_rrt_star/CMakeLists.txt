# The `field_rrt_star` planner (see README.md).
orfield_add_plugin(field_rrt_star SOURCES field_rrt_star_planner.cpp SCHEMA schema.yaml)

orfield_add_plugin_test(field_rrt_star field_rrt_star_planner_test.cpp DIR_MACRO PLANNER_PLUGIN_DIR)
