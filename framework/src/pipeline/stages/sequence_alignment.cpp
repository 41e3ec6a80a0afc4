#include "orfield/pipeline/stages/sequence_alignment.hpp"

#include <cstdint>
#include <memory>
#include <vector>

#include "orfield/observe/route_fit.hpp"
#include "orfield/plugin/frame_access.hpp"

namespace orfield::pipeline {
namespace {

struct StreamedTrajectory {
  std::vector<std::int64_t> indices;  // frame index of each pose
  core::Path trajectory;              // map frame
  std::shared_ptr<const core::Path> route;
  std::string sequence;  // of the first frame
};

core::Expected<StreamedTrajectory> streamTrajectory(plugin::Driver& driver) {
  StreamedTrajectory out;
  for (;;) {
    core::Frame frame;
    plugin::requestPoseOnly(&frame);  // the poses alone, where the driver can (no scans)
    const core::Status st = driver.next(&frame);
    if (st.code() == core::StatusCode::kEndOfData) break;
    if (!st.isOk()) return st.withContext("route alignment pass");
    out.indices.push_back(frame.index);
    out.trajectory.points.push_back(frame.pose.translation().head<2>());
    if (!out.route) out.route = frame.route, out.sequence = frame.sequence;
  }
  return out;
}

// The matched route index of every frame index 0..last (a skipped index takes the previous
// streamed frame's match).
std::vector<std::size_t> perFrameIndex(const std::vector<std::int64_t>& indices,
                                       const std::vector<std::size_t>& matched) {
  std::vector<std::size_t> per_index(static_cast<std::size_t>(indices.back()) + 1, 0);
  std::size_t k = 0;
  for (std::size_t i = 0; i < per_index.size(); ++i) {
    while (k + 1 < indices.size() && indices[k + 1] <= static_cast<std::int64_t>(i)) ++k;
    per_index[i] = matched[k];
  }
  return per_index;
}

}  // namespace

core::Status alignRouteByDtw(plugin::Driver& fresh_driver, observe::Observer* observer,
                             spdlog::logger& logger) {
  auto streamed = streamTrajectory(fresh_driver);
  if (!streamed) return streamed.status();
  const StreamedTrajectory& s = streamed.value();
  if (!s.route || s.indices.empty()) return core::Status::ok();
  // DTW aligns any route, however far: a route that does not belong to the trajectory would be
  // aligned and scored as if it did. Refused (the frame loop warns about a reversed one).
  ORFIELD_RETURN_IF_ERROR(
      observe::checkRouteDistance(observe::assessRouteFit(s.trajectory, *s.route),
                                  "route alignment (dtw), sequence " + s.sequence));
  const std::vector<std::size_t> matched = observe::dtwAlign(s.trajectory, *s.route);
  observer->setDtwAlignment(perFrameIndex(s.indices, matched));
  logger.info("route alignment: DTW over {} poses and {} route points", s.indices.size(),
              s.route->size());
  return core::Status::ok();
}

}  // namespace orfield::pipeline
