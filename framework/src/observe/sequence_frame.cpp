#include "orfield/observe/sequence_frame.hpp"

#include <cmath>

#include "orfield/observe/observer.hpp"

namespace orfield::observe {

std::pair<std::size_t, std::size_t> inWindowRun(const std::vector<core::Pose3>& poses,
                                                std::size_t index, double half_m) {
  const core::Pose3 to_ego = poses[index].inverse();
  auto inside = [&](std::size_t i) {
    const Eigen::Vector3d p = to_ego * poses[i].translation();
    return std::abs(p.x()) <= half_m && std::abs(p.y()) <= half_m;
  };
  std::size_t lo = index, hi = index;
  while (lo > 0 && inside(lo - 1)) --lo;
  while (hi + 1 < poses.size() && inside(hi + 1)) ++hi;
  return {lo, hi};
}

core::Expected<core::Frame> loadSequenceFrame(const io::KittiSequence& seq, std::size_t index,
                                              const SequenceFrameOptions& options) {
  if (index >= seq.size()) {
    return core::Status(core::StatusCode::kOutOfRange, seq.dir().string() + ": frame " +
                                                           std::to_string(index) + " of " +
                                                           std::to_string(seq.size()));
  }
  core::Frame frame;
  // The folder's last component ("…/sequences/00/" names "00" too).
  const auto& dir = seq.dir();
  frame.sequence = (dir.filename().empty() ? dir.parent_path() : dir).filename().string();
  frame.index = static_cast<std::int64_t>(index);
  frame.stamp_s =
      index < seq.times().size() ? seq.times()[index] : 0.1 * static_cast<double>(index);
  frame.pose = seq.poses()[index];
  if (seq.hasScans()) {
    auto scan = seq.readScan(index);
    if (!scan) return scan.status();
    frame.cloud = std::move(scan.value());
  }
  auto route = std::make_shared<core::Path>();
  if (seq.route()) {
    *route = *seq.route();
  } else if (options.route_from_trajectory) {
    for (const core::Pose3& p : seq.poses()) route->points.push_back(p.translation().head<2>());
    *route = core::resampleByArcLength(*route, 0.5);
  }
  frame.route = route;

  core::GroundTruth gt;
  const core::Pose3 to_ego = frame.pose.inverse();
  for (std::size_t i = index; i < seq.size(); ++i) {
    gt.future_ego.points.push_back((to_ego * seq.poses()[i].translation()).head<2>());
  }
  if (seq.hasScans()) {
    const auto [lo, hi] = inWindowRun(seq.poses(), index, options.window_half_m);
    const std::size_t last_scan = std::min(hi, seq.size() - 1);
    std::vector<core::Frame> others;
    for (std::size_t k : selectScanIndices(last_scan - lo + 1, options.full_scans)) {
      const std::size_t i = lo + k;
      auto scan = i < seq.size() ? seq.readScan(i)
                                 : core::Expected<core::PointCloud>(
                                       core::Status(core::StatusCode::kOutOfRange, "scan"));
      if (i == index || !scan) continue;
      core::Frame f;
      f.pose = seq.poses()[i];
      f.cloud = std::move(scan.value());
      others.push_back(std::move(f));
    }
    std::vector<const core::Frame*> ptrs;
    for (const auto& f : others) ptrs.push_back(&f);
    gt.full_observation = aggregateScans(frame, ptrs);
  }
  frame.ground_truth = std::move(gt);
  return frame;
}

}  // namespace orfield::observe
