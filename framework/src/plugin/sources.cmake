# framework/src/plugin: sources of the orfield::framework library.
target_sources(orfield_framework PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/plugin_kind.cpp
  ${CMAKE_CURRENT_LIST_DIR}/build_fingerprint.cpp
  ${CMAKE_CURRENT_LIST_DIR}/plugin_host.cpp
)
