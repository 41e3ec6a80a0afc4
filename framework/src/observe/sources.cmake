# framework/src/observe: the observation pipeline (BEV, aggregation, free space, route window,
# curves, EDT / Dijkstra helpers, training labels, pictures). OpenCV is used by picture.cpp only.
# (The geometric free space works on BEV cells without PCL: 5 ms instead of PCL's 31 ms per
# frame, docs/fields.md; orfield_find_pcl() stays available to plugins.)
target_sources(orfield_framework PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/bev_raster.cpp
  ${CMAKE_CURRENT_LIST_DIR}/route_window.cpp
  ${CMAKE_CURRENT_LIST_DIR}/dtw.cpp
  ${CMAKE_CURRENT_LIST_DIR}/route_fit.cpp
  ${CMAKE_CURRENT_LIST_DIR}/distance_transform.cpp
  ${CMAKE_CURRENT_LIST_DIR}/grid_dijkstra.cpp
  ${CMAKE_CURRENT_LIST_DIR}/curve.cpp
  ${CMAKE_CURRENT_LIST_DIR}/initial_field.cpp
  ${CMAKE_CURRENT_LIST_DIR}/field_builders.cpp
  ${CMAKE_CURRENT_LIST_DIR}/components.cpp
  ${CMAKE_CURRENT_LIST_DIR}/free_space_labels.cpp
  ${CMAKE_CURRENT_LIST_DIR}/free_space_geometric.cpp
  ${CMAKE_CURRENT_LIST_DIR}/observer.cpp
  ${CMAKE_CURRENT_LIST_DIR}/training_labels.cpp
  ${CMAKE_CURRENT_LIST_DIR}/dataset_format.cpp
  ${CMAKE_CURRENT_LIST_DIR}/dataset_builder.cpp
  ${CMAKE_CURRENT_LIST_DIR}/dataset_merge.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sequence_frame.cpp
  ${CMAKE_CURRENT_LIST_DIR}/field_set.cpp
  ${CMAKE_CURRENT_LIST_DIR}/picture.cpp
  ${CMAKE_CURRENT_LIST_DIR}/picture_palette.cpp
  ${CMAKE_CURRENT_LIST_DIR}/field_source_common.cpp
)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
target_link_libraries(orfield_framework PRIVATE nlohmann_json::nlohmann_json
                      opencv_core opencv_imgproc opencv_imgcodecs)
target_include_directories(orfield_framework SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
