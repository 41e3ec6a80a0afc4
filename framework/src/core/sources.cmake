# framework/src/core: sources of the orfield::framework library.
target_sources(orfield_framework PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/status.cpp
  ${CMAKE_CURRENT_LIST_DIR}/grid.cpp
  ${CMAKE_CURRENT_LIST_DIR}/or_field.cpp
  ${CMAKE_CURRENT_LIST_DIR}/pose.cpp
  ${CMAKE_CURRENT_LIST_DIR}/path.cpp
  ${CMAKE_CURRENT_LIST_DIR}/point_cloud.cpp
  ${CMAKE_CURRENT_LIST_DIR}/allocator.cpp
)
