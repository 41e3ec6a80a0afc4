# framework/src/config: sources of the orfield::framework library.
target_sources(orfield_framework PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/yaml_util.cpp
  ${CMAKE_CURRENT_LIST_DIR}/param_schema.cpp
  ${CMAKE_CURRENT_LIST_DIR}/param_sets.cpp
  ${CMAKE_CURRENT_LIST_DIR}/experiment.cpp
  ${CMAKE_CURRENT_LIST_DIR}/config_kind.cpp
)
