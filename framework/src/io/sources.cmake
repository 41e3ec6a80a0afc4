# framework/src/io: sources of the orfield::framework library.
target_sources(orfield_framework PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/atomic_file.cpp
  ${CMAKE_CURRENT_LIST_DIR}/text_parse.cpp
  ${CMAKE_CURRENT_LIST_DIR}/kitti_scan.cpp
  ${CMAKE_CURRENT_LIST_DIR}/kitti_sequence.cpp
  ${CMAKE_CURRENT_LIST_DIR}/kitti_sequence_reader.cpp
  ${CMAKE_CURRENT_LIST_DIR}/gps_csv.cpp
)
