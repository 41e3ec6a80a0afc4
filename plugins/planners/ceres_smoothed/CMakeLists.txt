# The `ceres_smoothed` planner (see README.md): wraps a base planner, smooths with Ceres.
find_package(Ceres REQUIRED)
orfield_add_plugin(ceres_smoothed SOURCES ceres_smoothed_planner.cpp SCHEMA schema.yaml
                   LINK Ceres::ceres)

orfield_add_plugin_test(ceres_smoothed ceres_smoothed_planner_test.cpp DIR_MACRO PLANNER_PLUGIN_DIR NEEDS field_bezier field_rrt_star)
