# framework/src/pipeline: sources of the orfield::framework library.
target_sources(orfield_framework PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/run_folder.cpp
  ${CMAKE_CURRENT_LIST_DIR}/dry_run.cpp
)
