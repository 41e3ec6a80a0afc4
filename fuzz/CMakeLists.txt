# libFuzzer targets, one per parser (issue 16): built only by the `fuzz` preset (clang,
# ORFIELD_FUZZ=ON), which configures nothing else. The parsers are compiled from their framework
# sources into one static library instrumented for coverage (fuzzer-no-link) and ASan + UBSan;
# no LibTorch, OpenCV or plugins (Embree is linked, uninstrumented, for the simulator's parameters). `make fuzz` / `make fuzz-smoke` build and run them
# (fuzz/run.sh); seed corpora are in fuzz/corpus/<target>/.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "ORFIELD_FUZZ needs clang (libFuzzer): use the fuzz preset")
endif()
set(_san address,undefined)
set(_src "${PROJECT_SOURCE_DIR}/framework/src")
add_library(orfield_fuzz_parsers STATIC
  ${_src}/core/status.cpp
  ${_src}/core/point_cloud.cpp
  ${_src}/core/path.cpp
  ${_src}/core/pose.cpp
  ${_src}/io/atomic_file.cpp
  ${_src}/io/text_parse.cpp
  ${_src}/io/kitti_scan.cpp
  ${_src}/io/kitti_sequence.cpp
  ${_src}/io/gps_csv.cpp
  ${_src}/geo/enu.cpp
  ${_src}/geo/road_graph.cpp
  ${_src}/config/yaml_util.cpp
  ${_src}/config/param_schema.cpp
  ${_src}/sim/sim_config.cpp
  ${_src}/sim/town.cpp
  ${_src}/sim/lidar.cpp
  ${_src}/sim/ego.cpp
  ${_src}/sim/vehicle.cpp
  ${_src}/sim/intervention_monitor.cpp
  ${_src}/sim/osm_noise.cpp
  ${_src}/observe/dataset_format.cpp
  ${_src}/learn/model_card.cpp
  ${_src}/learn/network_spec.cpp)
target_include_directories(orfield_fuzz_parsers PUBLIC "${PROJECT_SOURCE_DIR}/framework/include"
                           "${PROJECT_BINARY_DIR}/generated/include")
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(GeographicLib REQUIRED)
find_package(EXPAT REQUIRED)
find_package(ZLIB REQUIRED)
find_package(BZip2 REQUIRED)
find_package(Threads REQUIRED)
find_package(embree 3 REQUIRED)  # the simulator's LiDAR, linked by the sim config's parameter sources
target_include_directories(orfield_fuzz_parsers SYSTEM PRIVATE ${GeographicLib_INCLUDE_DIRS})
target_link_libraries(orfield_fuzz_parsers PUBLIC Eigen3::Eigen Boost::headers spdlog::spdlog
                      yaml-cpp nlohmann_json::nlohmann_json ${GeographicLib_LIBRARIES}
                      EXPAT::EXPAT ZLIB::ZLIB BZip2::BZip2 Threads::Threads embree)
target_compile_definitions(orfield_fuzz_parsers PUBLIC BOOST_DLL_USE_STD_FS)
# vptr off: libstdc++'s std::system_category() is an object of a type internal to libstdc++.so,
# which the vptr check cannot relate to std::error_category and reports as a bad member call
# (found by fuzz_osm_pbf on a PBF that makes libosmium throw std::system_error). The asan preset
# leaves vptr out too (docs/reliability.md).
target_compile_options(orfield_fuzz_parsers PUBLIC -fsanitize=fuzzer-no-link,${_san}
                       -fno-sanitize=vptr -fno-sanitize-recover=all -fno-omit-frame-pointer -g)

set(ORFIELD_FUZZ_TARGETS velodyne_bin labels poses calib times guidance gps_csv osm_xml osm_pbf
    sim_config sample_header model_card param_schema)
foreach(_t IN LISTS ORFIELD_FUZZ_TARGETS)
  add_executable(fuzz_${_t} fuzz_${_t}.cpp)
  target_link_libraries(fuzz_${_t} PRIVATE orfield_fuzz_parsers)
  target_link_options(fuzz_${_t} PRIVATE -fsanitize=fuzzer,${_san})
  set_target_properties(fuzz_${_t} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
endforeach()

# Third-party undefined behaviour that the fuzzers would otherwise stop at (each entry says why).
set_source_files_properties(${_src}/geo/road_graph.cpp PROPERTIES COMPILE_OPTIONS
  "-fsanitize-ignorelist=${CMAKE_CURRENT_SOURCE_DIR}/ubsan_ignorelist.txt")
