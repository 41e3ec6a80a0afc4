# framework/src/eval: metrics, ground truth, categories, trajectory fusion, the trajectory
# picture of the evaluation harness, the route-error statistics and the online test's coverage.
# OpenCV is used by map_canvas.cpp and panel_picture.cpp only (the drawing of pictures).
target_sources(orfield_framework PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/metrics.cpp
  ${CMAKE_CURRENT_LIST_DIR}/category.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ground_truth.cpp
  ${CMAKE_CURRENT_LIST_DIR}/fusion.cpp
  ${CMAKE_CURRENT_LIST_DIR}/map_canvas.cpp
  ${CMAKE_CURRENT_LIST_DIR}/trajectory_picture.cpp
  ${CMAKE_CURRENT_LIST_DIR}/panel_picture.cpp
  ${CMAKE_CURRENT_LIST_DIR}/route_error.cpp
  ${CMAKE_CURRENT_LIST_DIR}/coverage.cpp
)
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
target_link_libraries(orfield_framework PRIVATE opencv_core opencv_imgproc nlohmann_json::nlohmann_json)
target_include_directories(orfield_framework SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
