# The `rrt_star` planner (see README.md): OMPL's RRT*, linked privately.
orfield_add_plugin(rrt_star SOURCES rrt_star_planner.cpp SCHEMA schema.yaml LINK ompl::ompl)

orfield_add_plugin_test(rrt_star rrt_star_planner_test.cpp DIR_MACRO PLANNER_PLUGIN_DIR)
