# Unit tests of framework/src/observe (BEV, route window, curves, EDT, Dijkstra, free space) and
# the real-KITTI run of every field source (skipped when ../shared/data is absent).
orfield_add_test(observe_test SOURCES
  bev_raster_test.cpp
  route_window_test.cpp
  dtw_test.cpp
  route_fit_test.cpp
  curve_test.cpp
  distance_transform_test.cpp
  free_space_test.cpp
  free_space_geometric_test.cpp
  observer_test.cpp
  training_labels_test.cpp
  field_source_common_test.cpp
  field_hot_paths_test.cpp
  picture_palette_test.cpp
  sequence_frame_test.cpp)
orfield_add_test(field_sources_kitti_test SOURCES field_sources_kitti_test.cpp)
target_include_directories(field_sources_kitti_test PRIVATE ${PROJECT_SOURCE_DIR}/plugins/fields)
orfield_add_test(dataset_shard_test SOURCES dataset_shard_test.cpp)
