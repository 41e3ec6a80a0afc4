// PointCloud2 -> Scan: reads x, y, z (FLOAT32 or FLOAT64), an optional intensity and label of any
// numeric type from a sensor_msgs/PointCloud2 of any field layout (Velodyne, Livox, Ouster), checks
// the layout against the data (point_step, row_step, data size, field offsets), and drops points
// with a non-finite coordinate, counting them. C++17 (ROS 1 headers).
#pragma once

#include <sensor_msgs/PointCloud2.h>

#include <string>

#include "ros1_types.hpp"

namespace orfield::ros1 {

// Fills *scan; returns an empty string on success, else the reason naming the topic, the field
// and the value at fault (the scan is then unusable).
std::string convertCloud(const sensor_msgs::PointCloud2& msg, const CloudFields& fields,
                         const std::string& topic, Scan* scan);

}  // namespace orfield::ros1
