# serve_bench: jemalloc as the CLI uses it (common/jemalloc_conf.cpp), so the learned field's
# LibTorch buffers are timed as `orfield serve` runs them.
find_library(ORFIELD_JEMALLOC jemalloc)
if(ORFIELD_JEMALLOC)
  target_sources(serve_bench PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/common/jemalloc_conf.cpp")
  target_link_libraries(serve_bench PRIVATE ${ORFIELD_JEMALLOC})
endif()
