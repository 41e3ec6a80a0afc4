// template_driver: the smallest complete orfield driver. It streams `frames` frames of a car
// driving straight along the map's +x axis at 10 Hz: the pose, the time, an empty scan (a real
// driver fills frame->cloud), the whole straight OSM route and the driven future as ground
// truth. It shows the optional members: seek() (random access, for sharded runs) and publish()
// (what an online loop computed); command() (closed loop) is left out, so it is open loop.
// Copy this folder to start a driver (docs/writing-a-plugin.md).
#include <algorithm>
#include <cstdint>
#include <memory>
#include <string>

#include "orfield/plugin/frame_access.hpp"
#include "orfield/plugin/register.hpp"

namespace orfield_template_driver {

using orfield::core::Status;

constexpr double kPeriodS = 0.1;  // 10 Hz

struct Params {
  int frames = 20;
  double speed_mps = 5.0;
  double route_length_m = 300.0;

  Status validate() const {
    if (frames < 1)
      return orfield::core::invalidArgument("frames = " + std::to_string(frames) + " must be >= 1");
    if (!(speed_mps >= 0.0))
      return orfield::core::invalidArgument("speed_mps = " + std::to_string(speed_mps) +
                                            " must be >= 0");
    return Status::ok();
  }
};

class StraightDriver : public orfield::plugin::Driver {
 public:
  Status configure(const orfield::plugin::PluginContext& context) override {
    params_.frames = context.params["frames"].as<int>();
    params_.speed_mps = context.params["speed_mps"].as<double>();
    params_.route_length_m = context.params["route_length_m"].as<double>();
    logger_ = context.logger;
    ORFIELD_RETURN_IF_ERROR(params_.validate());
    auto route = std::make_shared<orfield::core::Path>();
    for (double x = 0.0; x <= params_.route_length_m; x += 1.0) route->points.emplace_back(x, 0.0);
    route_ = std::move(route);
    return Status::ok();
  }

  Status next(orfield::core::Frame* frame) override {
    if (frame == nullptr) return orfield::core::invalidArgument("frame must not be null");
    if (next_ >= params_.frames) {
      return {orfield::core::StatusCode::kEndOfData,
              "template_driver: " + std::to_string(params_.frames) + " frames streamed"};
    }
    const bool pose_only = orfield::plugin::isPoseOnlyRequest(*frame);
    *frame = orfield::core::Frame{};
    frame->sequence = "00";
    frame->index = next_;
    frame->stamp_s = next_ * kPeriodS;
    frame->pose = orfield::core::Pose3::Identity();
    frame->pose.translation().x() = params_.speed_mps * frame->stamp_s;
    frame->route = route_;
    if (!pose_only) frame->ground_truth = groundTruth(frame->pose.translation().x());
    ++next_;
    return Status::ok();
  }

  std::int64_t frameCount() const override { return params_.frames; }

  // Optional (the default says kUnimplemented and the runner reads sequentially): after seek(i),
  // next() returns the i-th frame exactly as a sequential read would.
  Status seek(std::int64_t index) override {
    if (index < 0)
      return orfield::core::invalidArgument("seek(" + std::to_string(index) + "): negative");
    next_ = std::min<std::int64_t>(index, params_.frames);
    return Status::ok();
  }

  // Optional (the default does nothing): a vehicle driver would publish the cycle's path and
  // status here; this one logs it.
  Status publish(const orfield::plugin::CycleReport& report) override {
    if (logger_ && report.path != nullptr)
      logger_->debug("frame {}: {} planned {} points", report.frame_index, report.method,
                     report.path->poses.size());
    return Status::ok();
  }

 private:
  // The driven future in the ego frame: straight ahead, to the end of the route.
  orfield::core::GroundTruth groundTruth(double x_m) const {
    orfield::core::GroundTruth truth;
    for (double s = 0.0; x_m + s <= params_.route_length_m && s <= 60.0; s += 0.5)
      truth.future_ego.points.emplace_back(s, 0.0);
    return truth;
  }

  Params params_;
  std::shared_ptr<spdlog::logger> logger_;
  std::shared_ptr<const orfield::core::Path> route_;
  std::int64_t next_ = 0;
};

}  // namespace orfield_template_driver

ORFIELD_REGISTER_DRIVER(orfield_template_driver::StraightDriver, "template_driver",
                        "Straight drive along +x: the smallest driver plugin (optional seek and "
                        "publish), to copy");
