# Google Benchmark programs, one per hot path: bench/<name>_bench.cpp becomes build/bench/bin/<name>_bench.
# `make bench` runs them all and writes build/bench/<program>.json. Benchmark names start with the
# plugin type or framework function they time. Extra dependencies: bench/<name>_bench.cmake.
find_package(benchmark REQUIRED)
file(GLOB _orfield_benches CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp")
foreach(_src IN LISTS _orfield_benches)
  get_filename_component(_name "${_src}" NAME_WE)
  # common/allocator_setup.cpp: the CLI's allocator settings, so that a benchmark times what a
  # run does.
  add_executable(${_name} "${_src}" "${CMAKE_CURRENT_SOURCE_DIR}/common/allocator_setup.cpp")
  target_link_libraries(${_name} PRIVATE orfield::framework benchmark::benchmark)
  target_compile_definitions(${_name} PRIVATE
    ORFIELD_PLUGIN_BUILD_DIR="${ORFIELD_PLUGIN_OUTPUT_DIR}"
    ORFIELD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(${_name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bench/bin")
  orfield_set_warnings(${_name})
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${_name}.cmake")
    include("${CMAKE_CURRENT_SOURCE_DIR}/${_name}.cmake")
  endif()
endforeach()
