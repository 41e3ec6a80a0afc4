# framework/src/plan: field energy, grid traversal and the algorithms shared by the planners.
target_sources(orfield_framework PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/field_energy.cpp
  ${CMAKE_CURRENT_LIST_DIR}/planning_circle.cpp
  ${CMAKE_CURRENT_LIST_DIR}/field_filters.cpp
  ${CMAKE_CURRENT_LIST_DIR}/synthetic_fields.cpp
  ${CMAKE_CURRENT_LIST_DIR}/bezier.cpp
)
target_sources(orfield_framework PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/field_bezier.cpp
  ${CMAKE_CURRENT_LIST_DIR}/field_rrt_star.cpp
)
