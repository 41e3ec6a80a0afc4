# framework/src/io: sources of the orfield::framework library.
target_sources(orfield_framework PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/atomic_file.cpp
)
