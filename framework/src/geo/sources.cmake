# framework/src/geo: ENU frames (GeographicLib), OSM road graphs (libosmium), route registration.
target_sources(orfield_framework PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/enu.cpp
  ${CMAKE_CURRENT_LIST_DIR}/osm_decompress.cpp
  ${CMAKE_CURRENT_LIST_DIR}/road_graph.cpp
  ${CMAKE_CURRENT_LIST_DIR}/route_registration.cpp
)
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(GeographicLib REQUIRED)
find_package(EXPAT REQUIRED)
find_package(ZLIB REQUIRED)
find_package(BZip2 REQUIRED)
find_package(Threads REQUIRED)
target_include_directories(orfield_framework SYSTEM PRIVATE ${GeographicLib_INCLUDE_DIRS})
target_link_libraries(orfield_framework PRIVATE ${GeographicLib_LIBRARIES} EXPAT::EXPAT ZLIB::ZLIB
                      BZip2::BZip2 Threads::Threads)
