# framework/src/sim: procedural town, Embree LiDAR simulator, ego motion, OSM noise, recorder.
target_sources(orfield_framework PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/town.cpp
  ${CMAKE_CURRENT_LIST_DIR}/lidar.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ego.cpp
  ${CMAKE_CURRENT_LIST_DIR}/osm_noise.cpp
)
find_package(embree 3 REQUIRED)
target_link_libraries(orfield_framework PRIVATE embree)
