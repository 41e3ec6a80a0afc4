# framework/src/log: sources of the orfield::framework library.
target_sources(orfield_framework PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/logging.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ompl_bridge.cpp
)

# Only ompl_bridge.cpp includes OMPL.
target_link_libraries(orfield_framework PRIVATE ompl::ompl)
