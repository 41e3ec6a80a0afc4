# The `ros1` driver and the orfield-bag converter (README.md, docs/deployment.md). They need
# Debian's ROS 1 packages (roscpp, rosbag, tf2_ros, the sensor/nav/visualization messages) and
# are skipped with a message where those are absent; nothing else in the build links ROS.
# ROS 1 message headers do not compile as C++20 (std::allocator<void>::rebind), so every file
# that includes a ROS header is C++17, in the static library orfield_ros1_bridge, whose headers
# carry no ROS type. Debian's rosbag/bag.h includes the ROS 2 era pluginlib (nested include
# folders), found below.
option(ORFIELD_WITH_ROS1 "Build the ros1 driver when ROS 1 is found (OFF: as on a machine without it)"
       ON)
if(NOT ORFIELD_WITH_ROS1)
  message(STATUS "ros1 driver skipped: ORFIELD_WITH_ROS1 is OFF")
  return()
endif()
set(_ros1_headers ros/ros.h rosbag/bag.h tf2_ros/transform_listener.h sensor_msgs/PointCloud2.h
    nav_msgs/Path.h nav_msgs/Odometry.h nav_msgs/OccupancyGrid.h visualization_msgs/MarkerArray.h
    std_msgs/String.h tf2_msgs/TFMessage.h)
set(_ros1_missing "")
foreach(_h IN LISTS _ros1_headers)
  string(MAKE_C_IDENTIFIER "ORFIELD_ROS1_H_${_h}" _var)
  find_path(${_var} "${_h}")
  if(NOT ${_var})
    list(APPEND _ros1_missing "${_h}")
  endif()
endforeach()
set(_ros1_nested "")
foreach(_pair pluginlib/class_loader.hpp:pluginlib class_loader/class_loader.hpp:class_loader
        rcpputils/shared_library.hpp:rcpputils rcutils/types.h:rcutils
        ament_index_cpp/get_package_prefix.hpp:ament_index_cpp)
  string(REPLACE ":" ";" _p "${_pair}")
  list(GET _p 0 _h)
  list(GET _p 1 _suffix)
  string(MAKE_C_IDENTIFIER "ORFIELD_ROS1_N_${_h}" _var)
  find_path(${_var} "${_h}" PATH_SUFFIXES "${_suffix}")
  if(${_var})
    list(APPEND _ros1_nested "${${_var}}")
  else()
    list(APPEND _ros1_missing "${_h}")
  endif()
endforeach()
set(_ros1_libs "")
foreach(_l roscpp rosbag rosbag_storage rostime cpp_common roscpp_serialization rosconsole
        xmlrpcpp tf2_ros tf2 console_bridge class_loader boost_system boost_thread)
  find_library(ORFIELD_ROS1_LIB_${_l} ${_l})
  if(ORFIELD_ROS1_LIB_${_l})
    list(APPEND _ros1_libs "${ORFIELD_ROS1_LIB_${_l}}")
  else()
    list(APPEND _ros1_missing "lib${_l}")
  endif()
endforeach()
if(_ros1_missing)
  string(JOIN ", " _m ${_ros1_missing})
  message(STATUS "ros1 driver skipped: ROS 1 not found (${_m}); scripts/install-deps.sh installs it")
  return()
endif()
message(STATUS "ros1 driver: building with ROS 1 from the system")

add_library(orfield_ros1_bridge STATIC cloud_conversion.cpp pose_lookup.cpp bag_source.cpp
            bag_writer.cpp online_node.cpp)
set_target_properties(orfield_ros1_bridge PROPERTIES
  CXX_STANDARD 17
  CXX_STANDARD_REQUIRED ON
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(orfield_ros1_bridge PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_include_directories(orfield_ros1_bridge SYSTEM PUBLIC ${_ros1_nested})
target_link_libraries(orfield_ros1_bridge PUBLIC Eigen3::Eigen ${_ros1_libs})
orfield_set_warnings(orfield_ros1_bridge)

orfield_add_plugin(ros1 SOURCES ros1_driver.cpp cycle_messages.cpp gps_route.cpp SCHEMA schema.yaml
                   LINK orfield_ros1_bridge)

add_executable(orfield_bag orfield_bag.cpp)
set_target_properties(orfield_bag PROPERTIES
  OUTPUT_NAME orfield-bag
  BUILD_RPATH "$ORIGIN/../lib;$<TARGET_FILE_DIR:orfield::framework>"
  INSTALL_RPATH "$ORIGIN/../lib")
target_link_libraries(orfield_bag PRIVATE orfield::framework orfield_ros1_bridge)
orfield_set_warnings(orfield_bag)
install(TARGETS orfield_bag RUNTIME DESTINATION bin)

if(TARGET GTest::gtest_main)
  add_executable(ros1_cloud_conversion_test cloud_conversion_test.cpp)
  set_target_properties(ros1_cloud_conversion_test PROPERTIES CXX_STANDARD 17)
  target_link_libraries(ros1_cloud_conversion_test PRIVATE orfield_ros1_bridge GTest::gtest_main)
  orfield_set_warnings(ros1_cloud_conversion_test)
  add_test(NAME ros1_cloud_conversion_test COMMAND ros1_cloud_conversion_test)
endif()
orfield_add_plugin_test(ros1 ros1_driver_test.cpp DIR_MACRO ROS1_PLUGIN_DIR
                        LINK orfield_ros1_bridge)

# The vehicle side of the rosmaster integration test (ros1_online_test.sh), C++17.
add_executable(orfield_ros1_test_node ros1_test_node.cpp)
set_target_properties(orfield_ros1_test_node PROPERTIES CXX_STANDARD 17)
target_link_libraries(orfield_ros1_test_node PRIVATE orfield_ros1_bridge)
orfield_set_warnings(orfield_ros1_test_node)

set(_ros1_cli "$<TARGET_FILE:orfield_cli>")
set(_ros1_bag "$<TARGET_FILE:orfield_bag>")
# Bag mode gives the ablation rows of the sequence the bag came from (times aside).
add_test(NAME ros1.bag_ablation_rows_equal_the_replayed_sequence
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/bag_ablation_test.sh" "${_ros1_cli}" "${_ros1_bag}")
# A real rosmaster on loopback: serve + the ros1 driver against a simulated vehicle. The latency
# reports (IOr/Bez, DOr/Bez) go to <build>/reports/ros1_latency_<case>.md.
file(MAKE_DIRECTORY "${PROJECT_BINARY_DIR}/reports")
foreach(_case faults watchdog deep)
  add_test(NAME ros1.online_${_case}
           COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/ros1_online_test.sh" ${_case} "${_ros1_cli}"
                   "${_ros1_bag}" "$<TARGET_FILE:orfield_ros1_test_node>"
                   "${PROJECT_BINARY_DIR}/reports/ros1_latency_${_case}.md")
  set_tests_properties(ros1.online_${_case} PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77
                       RUN_SERIAL ON)
endforeach()
# Nothing but the ros1 targets links ROS: the CLI and the framework stay ROS-free.
add_test(NAME ros1.cli_and_framework_do_not_link_ros
         COMMAND bash -c "! ldd \"$1\" \"$2\" | grep -E 'libroscpp|librosbag|libtf2'"
                 _ "${_ros1_cli}" "$<TARGET_FILE:orfield_framework>")
set_tests_properties(ros1.bag_ablation_rows_equal_the_replayed_sequence
                     ros1.online_faults ros1.online_watchdog ros1.online_deep
                     ros1.cli_and_framework_do_not_link_ros PROPERTIES
                     LABELS integration WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
                     ENVIRONMENT "ORFIELD_PLUGIN_PATH=;ORFIELD_TEST_TIME_SCALE=${ORFIELD_TEST_TIME_SCALE}")
set_tests_properties(ros1.bag_ablation_rows_equal_the_replayed_sequence PROPERTIES TIMEOUT 600)
