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
  ${_src}/geo/osm_decompress.cpp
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
  ${_src}/learn/network_spec.cpp
  # config::loadExperiment and what it calls (fuzz_experiment)
  ${_src}/config/experiment.cpp
  ${_src}/config/param_sets.cpp
  ${_src}/core/grid.cpp
  ${_src}/eval/fusion.cpp
  ${_src}/eval/metrics.cpp
  ${_src}/log/logging.cpp
  ${_src}/observe/bev_raster.cpp
  ${_src}/observe/components.cpp
  ${_src}/observe/curve.cpp
  ${_src}/observe/distance_transform.cpp
  ${_src}/observe/field_builders.cpp
  ${_src}/observe/free_space_geometric.cpp
  ${_src}/observe/free_space_labels.cpp
  ${_src}/observe/grid_dijkstra.cpp
  ${_src}/observe/initial_field.cpp
  ${_src}/observe/observer.cpp
  ${_src}/observe/route_window.cpp
  ${_src}/pipeline/settings/drive_settings.cpp
  ${_src}/pipeline/settings/evaluation_settings.cpp
  ${_src}/plugin/build_fingerprint.cpp
  ${_src}/plugin/plugin_host.cpp
  ${_src}/plugin/plugin_kind.cpp)
# PIC: the schema-only plugin libraries of fuzz_experiment link it too.
set_target_properties(orfield_fuzz_parsers PROPERTIES POSITION_INDEPENDENT_CODE ON)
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
                      EXPAT::EXPAT ZLIB::ZLIB BZip2::BZip2 Threads::Threads embree ${CMAKE_DL_LIBS})
target_compile_definitions(orfield_fuzz_parsers PUBLIC BOOST_DLL_USE_STD_FS)
# vptr off: libstdc++'s std::system_category() is an object of a type internal to libstdc++.so,
# which the vptr check cannot relate to std::error_category and reports as a bad member call
# (found by fuzz_osm_pbf on a PBF that makes libosmium throw std::system_error). The asan preset
# leaves vptr out too (docs/reliability.md).
target_compile_options(orfield_fuzz_parsers PUBLIC -fsanitize=fuzzer-no-link,${_san}
                       -fno-sanitize=vptr -fno-sanitize-recover=all -fno-omit-frame-pointer -g)

set(ORFIELD_FUZZ_TARGETS velodyne_bin labels poses calib times guidance gps_csv osm_xml osm_pbf
    osm_opl osm_gz
    sim_config sample_header model_card param_schema experiment)
foreach(_t IN LISTS ORFIELD_FUZZ_TARGETS)
  add_executable(fuzz_${_t} fuzz_${_t}.cpp)
  target_link_libraries(fuzz_${_t} PRIVATE orfield_fuzz_parsers)
  target_link_options(fuzz_${_t} PRIVATE -fsanitize=fuzzer,${_san})
  set_target_properties(fuzz_${_t} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
endforeach()

# Third-party undefined behaviour that the fuzzers would otherwise stop at (each entry says why).
set_source_files_properties(${_src}/geo/road_graph.cpp PROPERTIES COMPILE_OPTIONS
  "-fsanitize-ignorelist=${CMAKE_CURRENT_SOURCE_DIR}/ubsan_ignorelist.txt")

# fuzz_experiment's plugins: one schema-only library (schema_only_plugin.cpp) per in-tree plugin,
# its type the folder name (as its orfield_add_plugin() call says), its kind the parent folder,
# its schema the plugin's own schema.yaml, in <build>/fuzz-plugins/ where the target looks.
file(GLOB _schemas RELATIVE "${PROJECT_SOURCE_DIR}/plugins"
     "${PROJECT_SOURCE_DIR}/plugins/fields/*/schema.yaml"
     "${PROJECT_SOURCE_DIR}/plugins/planners/*/schema.yaml"
     "${PROJECT_SOURCE_DIR}/plugins/drivers/*/schema.yaml")
set(_kind_fields field_source)
set(_kind_planners planner)
set(_kind_drivers driver)
foreach(_schema IN LISTS _schemas)
  string(REGEX MATCH "^([a-z]+)/([a-z0-9_]+)/schema.yaml$" _m "${_schema}")
  set(_kind "${_kind_${CMAKE_MATCH_1}}")
  set(_type "${CMAKE_MATCH_2}")
  set(_dir "${PROJECT_SOURCE_DIR}/plugins/${CMAKE_MATCH_1}/${_type}")
  file(READ "${_dir}/CMakeLists.txt" _lists)
  if(NOT _lists MATCHES "orfield_add_plugin\\(${_type} ")
    message(FATAL_ERROR "fuzz: ${_dir} does not build a plugin of type '${_type}'")
  endif()
  file(READ "${PROJECT_SOURCE_DIR}/plugins/${_schema}" ORFIELD_SCHEMA_TEXT)
  set(ORFIELD_SCHEMA_FILE "${PROJECT_SOURCE_DIR}/plugins/${_schema}")
  set(_generated "${CMAKE_CURRENT_BINARY_DIR}/schema_only_${_type}_schema.cpp")
  configure_file("${PROJECT_SOURCE_DIR}/cmake/plugin_schema.cpp.in" "${_generated}" @ONLY)
  add_library(fuzz_schema_only_${_type} MODULE schema_only_plugin.cpp "${_generated}")
  target_link_libraries(fuzz_schema_only_${_type} PRIVATE orfield_fuzz_parsers)
  target_link_options(fuzz_schema_only_${_type} PRIVATE -fsanitize=${_san})
  target_compile_definitions(fuzz_schema_only_${_type} PRIVATE
    ORFIELD_FUZZ_PLUGIN_TYPE="${_type}" ORFIELD_FUZZ_PLUGIN_KIND="${_kind}")
  set_target_properties(fuzz_schema_only_${_type} PROPERTIES
    OUTPUT_NAME "orfield_plugin_${_type}" PREFIX ""
    LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/fuzz-plugins")
  add_dependencies(fuzz_experiment fuzz_schema_only_${_type})
endforeach()
