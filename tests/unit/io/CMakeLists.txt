orfield_add_test(io_test SOURCES gps_csv_test.cpp kitti_scan_test.cpp kitti_sequence_test.cpp
                 real_kitti_test.cpp)
