// PointCloud2 -> Scan: the Velodyne and Livox layouts convert exactly; missing x/y/z, a wrong
// point_step, a data size that does not match are errors naming the topic, field and value;
// NaN points are dropped and counted, not an error.
#include "cloud_conversion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

namespace orfield::ros1 {
namespace {

using sensor_msgs::PointField;

void addField(sensor_msgs::PointCloud2* m, const std::string& name, std::uint32_t off,
              std::uint8_t type) {
  PointField f;
  f.name = name;
  f.offset = off;
  f.datatype = type;
  f.count = 1;
  m->fields.push_back(f);
}

template <typename T>
void put(sensor_msgs::PointCloud2* m, std::size_t point, std::uint32_t off, T v) {
  std::memcpy(m->data.data() + point * m->point_step + off, &v, sizeof(T));
}

// Velodyne: x y z intensity (float32) ring (uint16) time (float32), point_step 22.
sensor_msgs::PointCloud2 velodyne(const std::vector<std::array<float, 4>>& pts) {
  sensor_msgs::PointCloud2 m;
  m.header.frame_id = "velodyne";
  m.header.stamp = ros::Time(12.5);
  addField(&m, "x", 0, PointField::FLOAT32);
  addField(&m, "y", 4, PointField::FLOAT32);
  addField(&m, "z", 8, PointField::FLOAT32);
  addField(&m, "intensity", 12, PointField::FLOAT32);
  addField(&m, "ring", 16, PointField::UINT16);
  addField(&m, "time", 18, PointField::FLOAT32);
  m.height = 1;
  m.width = static_cast<std::uint32_t>(pts.size());
  m.point_step = 22;
  m.row_step = m.point_step * m.width;
  m.data.assign(m.row_step, 0);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    for (int k = 0; k < 4; ++k) put<float>(&m, i, 4 * k, pts[i][k]);
    put<std::uint16_t>(&m, i, 16, static_cast<std::uint16_t>(i % 32));
  }
  return m;
}

// Livox (livox_ros_driver2, PointCloud2 format): x y z intensity float32, tag line uint8,
// timestamp float64; point_step 26.
sensor_msgs::PointCloud2 livox(const std::vector<std::array<float, 4>>& pts) {
  sensor_msgs::PointCloud2 m;
  m.header.frame_id = "livox_frame";
  addField(&m, "x", 0, PointField::FLOAT32);
  addField(&m, "y", 4, PointField::FLOAT32);
  addField(&m, "z", 8, PointField::FLOAT32);
  addField(&m, "intensity", 12, PointField::FLOAT32);
  addField(&m, "tag", 16, PointField::UINT8);
  addField(&m, "line", 17, PointField::UINT8);
  addField(&m, "timestamp", 18, PointField::FLOAT64);
  m.height = 1;
  m.width = static_cast<std::uint32_t>(pts.size());
  m.point_step = 26;
  m.row_step = m.point_step * m.width;
  m.data.assign(m.row_step, 0);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    for (int k = 0; k < 4; ++k) put<float>(&m, i, 4 * k, pts[i][k]);
    put<double>(&m, i, 18, 1e9 + static_cast<double>(i));
  }
  return m;
}

const std::vector<std::array<float, 4>> kPoints = {
    {1.5f, -2.25f, 0.125f, 0.5f}, {10.f, 3.f, -1.f, 1.f}, {-4.f, 0.f, 2.f, 0.f}};

void expectPoints(const Scan& s, const std::vector<std::array<float, 4>>& pts) {
  ASSERT_EQ(s.xyzi.size(), pts.size() * 4);
  for (std::size_t i = 0; i < pts.size(); ++i)
    for (int k = 0; k < 4; ++k) EXPECT_EQ(s.xyzi[4 * i + k], pts[i][k]) << i << "," << k;
}

TEST(CloudConversion, VelodyneLayoutConvertsExactly) {
  Scan s;
  ASSERT_EQ(convertCloud(velodyne(kPoints), CloudFields{}, "/points", &s), "");
  expectPoints(s, kPoints);
  EXPECT_EQ(s.frame_id, "velodyne");
  EXPECT_DOUBLE_EQ(s.stamp_s, 12.5);
  EXPECT_TRUE(s.labels.empty());
  EXPECT_EQ(s.dropped_nonfinite, 0u);
}

TEST(CloudConversion, LivoxLayoutConvertsExactly) {
  Scan s;
  ASSERT_EQ(convertCloud(livox(kPoints), CloudFields{}, "/livox/lidar", &s), "");
  expectPoints(s, kPoints);
  EXPECT_EQ(s.frame_id, "livox_frame");
}

TEST(CloudConversion, IntensityIsScaledAndOptional) {
  CloudFields f;
  f.intensity_scale = 0.5;
  Scan s;
  ASSERT_EQ(convertCloud(velodyne(kPoints), f, "/points", &s), "");
  EXPECT_FLOAT_EQ(s.xyzi[3], 0.25f);
  f.intensity = "reflectivity";  // absent: 0
  ASSERT_EQ(convertCloud(velodyne(kPoints), f, "/points", &s), "");
  EXPECT_EQ(s.xyzi[3], 0.f);
}

TEST(CloudConversion, LabelsAreReadWhenTheFieldExists) {
  sensor_msgs::PointCloud2 m = velodyne(kPoints);
  // Re-lay out with a uint32 label at 22.
  sensor_msgs::PointCloud2 l = m;
  l.point_step = 26;
  l.row_step = l.point_step * l.width;
  l.data.assign(l.row_step, 0);
  addField(&l, "label", 22, PointField::UINT32);
  for (std::size_t i = 0; i < kPoints.size(); ++i) {
    std::memcpy(l.data.data() + i * 26, m.data.data() + i * 22, 22);
    put<std::uint32_t>(&l, i, 22, 40u + static_cast<std::uint32_t>(i) + (7u << 16));
  }
  Scan s;
  ASSERT_EQ(convertCloud(l, CloudFields{}, "/points", &s), "");
  expectPoints(s, kPoints);
  ASSERT_EQ(s.labels.size(), 3u);
  EXPECT_EQ(s.labels[2], 42u + (7u << 16));
}

TEST(CloudConversion, AMissingCoordinateFieldIsAnErrorNamingTopicAndField) {
  sensor_msgs::PointCloud2 m = velodyne(kPoints);
  m.fields.erase(m.fields.begin() + 2);  // z
  Scan s;
  const std::string err = convertCloud(m, CloudFields{}, "/points", &s);
  EXPECT_NE(err.find("/points"), std::string::npos) << err;
  EXPECT_NE(err.find("no field 'z'"), std::string::npos) << err;
  EXPECT_NE(err.find("x, y, intensity, ring, time"), std::string::npos) << err;
}

TEST(CloudConversion, AWrongPointStepIsAnErrorNamingIt) {
  sensor_msgs::PointCloud2 m = velodyne(kPoints);
  m.point_step = 10;  // fields up to offset 18 do not fit; row_step and size no longer agree
  Scan s;
  std::string err = convertCloud(m, CloudFields{}, "/points", &s);
  EXPECT_NE(err.find("point_step = 10"), std::string::npos) << err;
  m.point_step = 0;
  err = convertCloud(m, CloudFields{}, "/points", &s);
  EXPECT_NE(err.find("point_step = 0"), std::string::npos) << err;
}

TEST(CloudConversion, ADataSizeThatDoesNotMatchIsAnErrorNamingBoth) {
  sensor_msgs::PointCloud2 m = velodyne(kPoints);
  m.data.resize(m.data.size() - 5);
  Scan s;
  const std::string err = convertCloud(m, CloudFields{}, "/points", &s);
  EXPECT_NE(err.find("data has 61 bytes"), std::string::npos) << err;
  EXPECT_NE(err.find("= 66"), std::string::npos) << err;
}

TEST(CloudConversion, AnIntegerCoordinateIsAnErrorNamingTheDatatype) {
  sensor_msgs::PointCloud2 m = velodyne(kPoints);
  m.fields[0].datatype = PointField::INT32;
  Scan s;
  const std::string err = convertCloud(m, CloudFields{}, "/points", &s);
  EXPECT_NE(err.find("field 'x' has datatype 5"), std::string::npos) << err;
}

TEST(CloudConversion, NanPointsAreDroppedAndCountedNotAnError) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<std::array<float, 4>> pts = kPoints;
  pts.push_back({nan, nan, nan, 0.f});
  pts.push_back({1.f, std::numeric_limits<float>::infinity(), 0.f, 0.f});
  Scan s;
  ASSERT_EQ(convertCloud(velodyne(pts), CloudFields{}, "/points", &s), "");
  expectPoints(s, kPoints);
  EXPECT_EQ(s.dropped_nonfinite, 2u);
  EXPECT_EQ(s.points_in_message, 5u);
}

TEST(CloudConversion, AnOrganisedCloudWithRowPaddingConverts) {
  sensor_msgs::PointCloud2 m = velodyne(kPoints);
  // 2 rows of 3 points, 4 bytes of padding per row.
  sensor_msgs::PointCloud2 o = m;
  o.height = 2;
  o.row_step = m.row_step + 4;
  o.data.assign(o.row_step * 2, 0);
  std::memcpy(o.data.data(), m.data.data(), m.row_step);
  std::memcpy(o.data.data() + o.row_step, m.data.data(), m.row_step);
  Scan s;
  ASSERT_EQ(convertCloud(o, CloudFields{}, "/points", &s), "");
  EXPECT_EQ(s.xyzi.size(), 24u);
  EXPECT_EQ(s.xyzi[12], kPoints[0][0]);
}

}  // namespace
}  // namespace orfield::ros1
