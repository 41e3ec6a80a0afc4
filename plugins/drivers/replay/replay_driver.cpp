// replay: streams a sequence of the SemanticKITTI layout (real KITTI or `orfield simulate`
// output) as frames; ground truth (the driven future, the aggregated full observation) is attached
// for oracles and the evaluator. Works without scans, from poses and route alone (KITTI 08).
// Seeks (plugin/frame_access.hpp): position p is frame start_frame + p * stride; nothing of a
// frame depends on the frames read before it, and a pose-only read touches no file.
#include <algorithm>
#include <memory>
#include <string>

#include "orfield/io/kitti_sequence_reader.hpp"
#include "orfield/plugin/frame_access.hpp"
#include "orfield/plugin/register.hpp"

namespace orfield_replay {

using orfield::core::Status;

struct Params {
  std::string root;
  std::string sequence = "00";
  int start_frame = 0;
  int max_frames = -1;
  int stride = 1;
  bool ground_truth = true;
  double future_length_m = 60.0;
  int full_observation_frames = 0;
  int full_observation_step = 5;

  Status validate() const {
    if (root.empty())
      return orfield::core::invalidArgument("root = \"\": the dataset root is required");
    if (sequence.empty())
      return orfield::core::invalidArgument("sequence = \"\" must name a folder");
    if (stride < 1)
      return orfield::core::invalidArgument("stride = " + std::to_string(stride) + " must be >= 1");
    if (!(future_length_m > 0.0)) {
      return orfield::core::invalidArgument("future_length_m = " + std::to_string(future_length_m) +
                                            " must be > 0");
    }
    return Status::ok();
  }
};

class ReplayDriver : public orfield::plugin::Driver {
 public:
  Status configure(const orfield::plugin::PluginContext& context) override {
    const YAML::Node& p = context.params;
    logger_ = context.logger;
    params_.root = p["root"] ? p["root"].as<std::string>() : std::string();
    params_.sequence = p["sequence"].as<std::string>();
    params_.start_frame = p["start_frame"].as<int>();
    params_.max_frames = p["max_frames"].as<int>();
    params_.stride = p["stride"].as<int>();
    params_.ground_truth = p["ground_truth"].as<bool>();
    params_.future_length_m = p["future_length_m"].as<double>();
    params_.full_observation_frames = p["full_observation_frames"].as<int>();
    params_.full_observation_step = p["full_observation_step"].as<int>();
    ORFIELD_RETURN_IF_ERROR(params_.validate());
    std::filesystem::path root = params_.root;
    if (root.is_relative() && !context.config_dir.empty()) root = context.config_dir / root;
    auto seq = orfield::io::KittiSequence::open(root / "sequences" / params_.sequence);
    if (!seq) return seq.status().withContext("replay");
    seq_ = std::make_unique<orfield::io::KittiSequence>(std::move(*seq));
    if (static_cast<std::size_t>(params_.start_frame) >= seq_->size()) {
      return orfield::core::invalidArgument(
          "replay: start_frame = " + std::to_string(params_.start_frame) + " but " +
          seq_->dir().string() + " has " + std::to_string(seq_->size()) + " frames");
    }
    if (seq_->route()) route_ = std::make_shared<const orfield::core::Path>(*seq_->route());
    next_ = static_cast<std::size_t>(params_.start_frame);
    return Status::ok();
  }

  Status next(orfield::core::Frame* frame) override {
    if (frame == nullptr) return orfield::core::invalidArgument("frame must not be null");
    if (!seq_) return orfield::core::failedPrecondition("replay: next() before configure()");
    if (next_ >= seq_->size() || (params_.max_frames >= 0 && streamed_ >= params_.max_frames)) {
      return {orfield::core::StatusCode::kEndOfData, "replay: end of " + seq_->dir().string()};
    }
    // Advance first: a frame that cannot be read costs only itself (the error names it in
    // `frame`, and the next call delivers the next frame).
    const std::size_t i = next_;
    const bool pose_only = orfield::plugin::isPoseOnlyRequest(*frame);
    next_ += static_cast<std::size_t>(params_.stride);
    ++streamed_;
    frame->sequence = params_.sequence;
    frame->index = static_cast<std::int64_t>(i);
    frame->stamp_s = seq_->times()[i];
    frame->pose = seq_->poses()[i];
    frame->route = route_;
    frame->cloud = {};
    frame->ground_truth.reset();
    if (pose_only) return Status::ok();
    if (seq_->hasScans() && i < scanCount()) {
      orfield::io::ScanReadStats stats;
      auto cloud = seq_->readScan(i, &stats);
      if (!cloud) return cloud.status().withContext("replay frame " + std::to_string(i));
      frame->cloud = std::move(*cloud);
      if (stats.dropped_nonfinite > 0) {
        dropped_nonfinite_ += stats.dropped_nonfinite;
        if (logger_) {
          logger_->warn(
              "replay frame {}: dropped {} of {} points with a NaN or inf value ({} so "
              "far) in {}",
              i, stats.dropped_nonfinite, stats.points_in_file, dropped_nonfinite_,
              seq_->scanPath(i).string());
        }
      }
    }
    if (params_.ground_truth) {
      orfield::core::GroundTruth gt;
      ORFIELD_RETURN_IF_ERROR(
          fillGroundTruth(i, &gt).withContext("replay frame " + std::to_string(i)));
      frame->ground_truth = std::move(gt);
    }
    return Status::ok();
  }

  // Position p of the stream: frame start_frame + p * stride (the end when past it).
  Status seek(std::int64_t position) override {
    if (!seq_) return orfield::core::failedPrecondition("replay: seek() before configure()");
    if (position < 0) {
      return orfield::core::invalidArgument("replay: seek(" + std::to_string(position) +
                                            "): the position must be >= 0");
    }
    const std::int64_t end = frameCount();
    const std::int64_t p = std::min(position, end);
    next_ = static_cast<std::size_t>(params_.start_frame + p * params_.stride);
    streamed_ = static_cast<int>(p);
    return Status::ok();
  }

  std::int64_t frameCount() const override {
    if (!seq_) return -1;
    const std::int64_t left =
        (static_cast<std::int64_t>(seq_->size()) - params_.start_frame + params_.stride - 1) /
        params_.stride;
    return params_.max_frames >= 0 ? std::min<std::int64_t>(left, params_.max_frames) : left;
  }

 private:
  std::size_t scanCount() const { return seq_->scanCount(); }

  Status fillGroundTruth(std::size_t i, orfield::core::GroundTruth* gt) const {
    const orfield::core::Pose3 inv = seq_->poses()[i].inverse();
    double length = 0.0;
    Eigen::Vector2d last(0, 0);
    gt->future_ego.points.push_back(last);
    for (std::size_t k = i + 1; k < seq_->size() && length < params_.future_length_m; ++k) {
      const Eigen::Vector2d p = (inv * seq_->poses()[k].translation()).head<2>();
      const double step = (p - last).norm();
      if (step < 1e-3) continue;
      length += step;
      gt->future_ego.points.push_back(p);
      last = p;
    }
    if (params_.full_observation_frames > 0 && seq_->hasScans()) {
      const long lo = static_cast<long>(i) - params_.full_observation_frames;
      const long hi = static_cast<long>(i) + params_.full_observation_frames;
      for (long k = std::max(0L, lo); k <= hi; k += params_.full_observation_step) {
        if (static_cast<std::size_t>(k) >= scanCount()) continue;
        auto scan = seq_->readScan(static_cast<std::size_t>(k));
        if (!scan) return scan.status().withContext("replay full observation");
        const orfield::core::Pose3 to_i = inv * seq_->poses()[static_cast<std::size_t>(k)];
        const bool labels = scan->hasLabels();
        for (std::size_t j = 0; j < scan->size(); ++j) {
          const auto& q = scan->points[j];
          const Eigen::Vector3d v = to_i * Eigen::Vector3d(q.x, q.y, q.z);
          gt->full_observation.points.push_back({static_cast<float>(v.x()),
                                                 static_cast<float>(v.y()),
                                                 static_cast<float>(v.z()), q.intensity});
          if (labels) gt->full_observation.labels.push_back(scan->labels[j]);
        }
      }
      if (gt->full_observation.labels.size() != gt->full_observation.points.size()) {
        gt->full_observation.labels.clear();
      }
    }
    return Status::ok();
  }

  Params params_;
  std::shared_ptr<spdlog::logger> logger_;
  std::size_t dropped_nonfinite_ = 0;  // non-finite points removed from the streamed scans
  std::unique_ptr<orfield::io::KittiSequence> seq_;
  std::shared_ptr<const orfield::core::Path> route_;
  std::size_t next_ = 0;
  int streamed_ = 0;
};

}  // namespace orfield_replay

ORFIELD_REGISTER_DRIVER(
    orfield_replay::ReplayDriver, "replay",
    "Streams a SemanticKITTI-layout sequence (scans optional) with ground truth");
