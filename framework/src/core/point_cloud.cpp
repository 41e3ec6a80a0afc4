#include "orfield/core/point_cloud.hpp"

#include <string>

namespace orfield::core {

Status PointCloud::validate() const {
  if (!labels.empty() && labels.size() != points.size()) {
    return invalidArgument("point cloud has " + std::to_string(points.size()) + " points but " +
                           std::to_string(labels.size()) + " labels");
  }
  return Status::ok();
}

}  // namespace orfield::core
