# Unit tests of framework/src/plan: grid traversal, field energy, planning circle, filters and the
# Field-Bezier / Field-RRT* algorithms on hand-built fields.
orfield_add_test(plan_unit_test SOURCES
  grid_traversal_test.cpp
  field_energy_test.cpp
  planning_circle_test.cpp
  field_filters_test.cpp
  field_bezier_test.cpp
  field_rrt_star_test.cpp
  authors_rrt_test.cpp
  rrt_tree_test.cpp
  plan_picture_test.cpp)
# rrt_tree_test.cpp tests the own Field-RRT*'s private tree header.
target_include_directories(plan_unit_test PRIVATE "${PROJECT_SOURCE_DIR}/framework/src/plan")
