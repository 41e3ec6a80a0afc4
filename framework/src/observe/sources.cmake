# framework/src/observe: the observation pipeline (BEV, aggregation, free space, route window,
# curves, EDT / Dijkstra helpers, training labels).
target_sources(orfield_framework PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/bev_raster.cpp
  ${CMAKE_CURRENT_LIST_DIR}/route_window.cpp
  ${CMAKE_CURRENT_LIST_DIR}/distance_transform.cpp
  ${CMAKE_CURRENT_LIST_DIR}/grid_dijkstra.cpp
  ${CMAKE_CURRENT_LIST_DIR}/curve.cpp
  ${CMAKE_CURRENT_LIST_DIR}/initial_field.cpp
)
