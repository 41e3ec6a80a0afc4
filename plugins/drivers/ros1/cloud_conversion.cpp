// PointCloud2 -> Scan (see cloud_conversion.hpp).
#include "cloud_conversion.hpp"

#include <cmath>
#include <cstring>
#include <optional>

namespace orfield::ros1 {
namespace {

using sensor_msgs::PointField;

std::size_t typeSize(std::uint8_t datatype) {
  switch (datatype) {
    case PointField::INT8:
    case PointField::UINT8:
      return 1;
    case PointField::INT16:
    case PointField::UINT16:
      return 2;
    case PointField::INT32:
    case PointField::UINT32:
    case PointField::FLOAT32:
      return 4;
    case PointField::FLOAT64:
      return 8;
    default:
      return 0;
  }
}

template <typename T>
double load(const std::uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  return static_cast<double>(v);
}

double readValue(const std::uint8_t* p, std::uint8_t datatype) {
  switch (datatype) {
    case PointField::INT8:
      return load<std::int8_t>(p);
    case PointField::UINT8:
      return load<std::uint8_t>(p);
    case PointField::INT16:
      return load<std::int16_t>(p);
    case PointField::UINT16:
      return load<std::uint16_t>(p);
    case PointField::INT32:
      return load<std::int32_t>(p);
    case PointField::UINT32:
      return load<std::uint32_t>(p);
    case PointField::FLOAT32:
      return load<float>(p);
    default:
      return load<double>(p);
  }
}

struct Field {
  std::uint32_t offset = 0;
  std::uint8_t datatype = 0;
};

std::string fieldList(const sensor_msgs::PointCloud2& msg) {
  std::string s;
  for (const PointField& f : msg.fields) s += (s.empty() ? "" : ", ") + f.name;
  return s.empty() ? "none" : s;
}

// Finds `name`; an error for a missing required field, a bad type or an offset past point_step.
std::string findField(const sensor_msgs::PointCloud2& msg, const std::string& name, bool required,
                      bool coordinate, const std::string& topic, std::optional<Field>* out) {
  for (const PointField& f : msg.fields) {
    if (f.name != name) continue;
    const std::size_t size = typeSize(f.datatype);
    if (size == 0) {
      return topic + ": PointCloud2 field '" + name + "' has an unknown datatype " +
             std::to_string(f.datatype);
    }
    if (coordinate && f.datatype != PointField::FLOAT32 && f.datatype != PointField::FLOAT64) {
      return topic + ": PointCloud2 field '" + name + "' has datatype " +
             std::to_string(f.datatype) + "; a coordinate must be FLOAT32 (7) or FLOAT64 (8)";
    }
    if (f.offset + size > msg.point_step) {
      return topic + ": PointCloud2 field '" + name + "' at offset " + std::to_string(f.offset) +
             " (" + std::to_string(size) +
             " bytes) does not fit point_step = " + std::to_string(msg.point_step);
    }
    *out = Field{f.offset, f.datatype};
    return {};
  }
  if (required) {
    return topic + ": PointCloud2 has no field '" + name + "' (fields: " + fieldList(msg) + ")";
  }
  return {};
}

std::string checkLayout(const sensor_msgs::PointCloud2& msg, const std::string& topic) {
  if (msg.is_bigendian) return topic + ": PointCloud2 is_bigendian = true is not supported";
  if (msg.point_step == 0) return topic + ": PointCloud2 point_step = 0";
  const std::uint64_t row = static_cast<std::uint64_t>(msg.width) * msg.point_step;
  if (msg.row_step < row) {
    return topic + ": PointCloud2 row_step = " + std::to_string(msg.row_step) + " < width (" +
           std::to_string(msg.width) + ") x point_step (" + std::to_string(msg.point_step) + ")";
  }
  const std::uint64_t expected = static_cast<std::uint64_t>(msg.row_step) * msg.height;
  if (msg.data.size() != expected) {
    return topic + ": PointCloud2 data has " + std::to_string(msg.data.size()) +
           " bytes but height (" + std::to_string(msg.height) + ") x row_step (" +
           std::to_string(msg.row_step) + ") = " + std::to_string(expected);
  }
  return {};
}

}  // namespace

std::string convertCloud(const sensor_msgs::PointCloud2& msg, const CloudFields& fields,
                         const std::string& topic, Scan* scan) {
  std::string err = checkLayout(msg, topic);
  std::optional<Field> fx, fy, fz, fi, fl;
  if (err.empty()) err = findField(msg, fields.x, true, true, topic, &fx);
  if (err.empty()) err = findField(msg, fields.y, true, true, topic, &fy);
  if (err.empty()) err = findField(msg, fields.z, true, true, topic, &fz);
  if (err.empty() && !fields.intensity.empty())
    err = findField(msg, fields.intensity, false, false, topic, &fi);
  if (err.empty() && !fields.label.empty())
    err = findField(msg, fields.label, false, false, topic, &fl);
  if (!err.empty()) return err;
  scan->stamp = {msg.header.stamp.sec, msg.header.stamp.nsec};
  scan->stamp_s = msg.header.stamp.toSec();
  scan->frame_id = msg.header.frame_id;
  scan->xyzi.clear();
  scan->labels.clear();
  scan->dropped_nonfinite = 0;
  scan->points_in_message = static_cast<std::size_t>(msg.width) * msg.height;
  scan->xyzi.reserve(scan->points_in_message * 4);
  if (fl) scan->labels.reserve(scan->points_in_message);
  for (std::uint32_t r = 0; r < msg.height; ++r) {
    const std::uint8_t* row = msg.data.data() + static_cast<std::size_t>(r) * msg.row_step;
    for (std::uint32_t c = 0; c < msg.width; ++c) {
      const std::uint8_t* p = row + static_cast<std::size_t>(c) * msg.point_step;
      const double x = readValue(p + fx->offset, fx->datatype);
      const double y = readValue(p + fy->offset, fy->datatype);
      const double z = readValue(p + fz->offset, fz->datatype);
      const double i = fi ? readValue(p + fi->offset, fi->datatype) * fields.intensity_scale : 0.0;
      if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z) || !std::isfinite(i)) {
        ++scan->dropped_nonfinite;
        continue;
      }
      scan->xyzi.insert(scan->xyzi.end(), {static_cast<float>(x), static_cast<float>(y),
                                           static_cast<float>(z), static_cast<float>(i)});
      if (fl)
        scan->labels.push_back(static_cast<std::uint32_t>(readValue(p + fl->offset, fl->datatype)));
    }
  }
  return {};
}

}  // namespace orfield::ros1
