orfield_add_test(sim_test SOURCES town_test.cpp lidar_test.cpp ego_test.cpp recorder_test.cpp
                 realism_test.cpp)
orfield_add_test(closed_loop_test SOURCES closed_loop_test.cpp)
