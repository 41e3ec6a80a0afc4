find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
orfield_add_test(eval_test SOURCES metrics_test.cpp category_test.cpp ground_truth_test.cpp
                 fusion_test.cpp trajectory_picture_test.cpp route_error_test.cpp
                 coverage_test.cpp panel_picture_test.cpp
                 LINK opencv_core opencv_imgcodecs)
target_include_directories(eval_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
