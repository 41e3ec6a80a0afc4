orfield_add_test(core_test SOURCES status_test.cpp grid_test.cpp or_field_test.cpp pose_test.cpp
                 path_test.cpp point_cloud_test.cpp)
