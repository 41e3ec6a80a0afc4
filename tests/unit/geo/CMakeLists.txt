# road_graph_test writes .osm.gz / .osm.bz2 files with libosmium's compressors (zlib, bzip2).
find_package(ZLIB REQUIRED)
find_package(BZip2 REQUIRED)
orfield_add_test(geo_test SOURCES enu_test.cpp road_graph_test.cpp route_registration_test.cpp
                 LINK ZLIB::ZLIB BZip2::BZip2)
