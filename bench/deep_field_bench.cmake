# deep_field_bench: LibTorch through orfield::learn, jemalloc as the CLI uses it
# (common/jemalloc_conf.cpp); deep_field_glibc_bench: the same program on glibc's malloc.
target_link_libraries(deep_field_bench PRIVATE orfield::learn)
find_library(ORFIELD_JEMALLOC jemalloc)
if(ORFIELD_JEMALLOC)
  target_sources(deep_field_bench PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/common/jemalloc_conf.cpp")
  target_link_libraries(deep_field_bench PRIVATE ${ORFIELD_JEMALLOC})
endif()
add_executable(deep_field_glibc_bench "${CMAKE_CURRENT_SOURCE_DIR}/deep_field_bench.cpp"
               "${CMAKE_CURRENT_SOURCE_DIR}/common/allocator_setup.cpp")
target_link_libraries(deep_field_glibc_bench PRIVATE orfield::framework orfield::learn
                      benchmark::benchmark)
target_compile_definitions(deep_field_glibc_bench PRIVATE
  ORFIELD_PLUGIN_BUILD_DIR="${ORFIELD_PLUGIN_OUTPUT_DIR}"
  ORFIELD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(deep_field_glibc_bench PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bench/bin")
orfield_set_warnings(deep_field_glibc_bench)
