orfield_add_test(geo_test SOURCES enu_test.cpp road_graph_test.cpp route_registration_test.cpp)
