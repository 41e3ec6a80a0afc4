# framework/src/sim: procedural town, Embree LiDAR simulator, ego motion, OSM noise, recorder.
target_sources(orfield_framework PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/town.cpp
  ${CMAKE_CURRENT_LIST_DIR}/lidar.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ego.cpp
  ${CMAKE_CURRENT_LIST_DIR}/osm_noise.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sim_config.cpp
  ${CMAKE_CURRENT_LIST_DIR}/recorder.cpp
  ${CMAKE_CURRENT_LIST_DIR}/town_picture.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scan_stats.cpp
  ${CMAKE_CURRENT_LIST_DIR}/vehicle.cpp
  ${CMAKE_CURRENT_LIST_DIR}/intervention_monitor.cpp
  ${CMAKE_CURRENT_LIST_DIR}/closed_loop.cpp
)
find_package(embree 3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
target_link_libraries(orfield_framework PRIVATE embree opencv_core opencv_imgproc opencv_imgcodecs)
