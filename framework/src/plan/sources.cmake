# framework/src/plan: field energy, grid traversal and the algorithms shared by the planners.
target_sources(orfield_framework PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/field_energy.cpp
  ${CMAKE_CURRENT_LIST_DIR}/planning_circle.cpp
  ${CMAKE_CURRENT_LIST_DIR}/field_filters.cpp
  ${CMAKE_CURRENT_LIST_DIR}/synthetic_fields.cpp
  ${CMAKE_CURRENT_LIST_DIR}/bezier.cpp
)
target_sources(orfield_framework PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/field_bezier.cpp
  ${CMAKE_CURRENT_LIST_DIR}/field_rrt_star.cpp
  ${CMAKE_CURRENT_LIST_DIR}/authors_rrt.cpp
)

# OpenCV: pictures of planning results, and cv::circle for the authors' pseudo targets.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
target_sources(orfield_framework PRIVATE ${CMAKE_CURRENT_LIST_DIR}/plan_picture.cpp)
target_include_directories(orfield_framework SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(orfield_framework PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)
