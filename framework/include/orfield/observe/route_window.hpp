// Local OSM route window: where the ego is on the route (causal localisation, or the paper's
// whole-sequence DTW alignment for evaluation) and the window of the route around that point
// (the 32 m sensor swath, RDP-simplified to find U-turns, cut at them). Metres throughout.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "orfield/core/expected.hpp"
#include "orfield/core/path.hpp"
#include "orfield/core/pose.hpp"
#include "orfield/core/status.hpp"
#include "orfield/export.hpp"

namespace orfield::observe {

struct ORFIELD_API RouteWindowParams {
  double swath_m = 32.0;           // keep route points within this distance of the matched point
  double rdp_epsilon_m = 1.0;      // RDP tolerance used to find rapid turns [m]
  double uturn_cos = -0.9;         // an RDP vertex whose segments' cosine is below this is a U-turn
  double heading_gate_deg = 90.0;  // causal: route direction within this of the ego heading
  double max_advance_m = 30.0;     // causal: how far along the route one update may move [m]
  double max_offset_m = 40.0;      // causal: a match farther than this from the ego is "lost"
  // causal: the first match is searched only within max_advance_m of the route's start (a
  // vehicle that starts its route, e.g. a closed tour that passes its start again), instead of
  // along the whole route.
  bool first_match_at_start = false;

  core::Status validate() const;
};

// Indices of the points the Ramer-Douglas-Peucker simplification keeps (first and last always).
ORFIELD_API std::vector<std::size_t> rdpIndices(const std::vector<Eigen::Vector2d>& points,
                                                double epsilon);

// Causal localisation: nearest route point whose local direction passes the heading gate,
// searched only forward from the previous match (monotone progress, no future poses).
class ORFIELD_API CausalRouteLocaliser {
 public:
  explicit CausalRouteLocaliser(RouteWindowParams params = {}) : params_(params) {}
  // The route index matched for `ego` (map frame); nullopt when the route is empty or no point
  // within max_offset_m passes the gate (the previous match is then kept for the next call).
  std::optional<std::size_t> update(const core::Path& route_map, const core::Pose2& ego);
  void reset() { last_.reset(); }

 private:
  RouteWindowParams params_;
  std::optional<std::size_t> last_;
};

// The paper's evaluation alignment: DTW between the whole trajectory and the whole route; for
// every trajectory index the geometrically closest of its matched route indices. Non-causal:
// uses the future trajectory, for evaluation only. Empty when either input is empty.
ORFIELD_API std::vector<std::size_t> dtwAlign(const core::Path& trajectory,
                                              const core::Path& route);

struct RouteWindow {
  core::Path points;            // the local route in the ego frame [m], in driving order
  std::size_t matched = 0;      // index in `points` of the matched route point
  std::size_t route_begin = 0;  // route index of points.points.front()
};

// The window around route index `matched` (route in the map frame), transformed into the ego
// frame: the contiguous run within swath_m of the matched point, cut at the first U-turn ahead
// and behind. Fails when the route is empty or `matched` is out of range.
ORFIELD_API core::Expected<RouteWindow> extractRouteWindow(const core::Path& route_map,
                                                           std::size_t matched,
                                                           const core::Pose2& ego_in_map,
                                                           const RouteWindowParams& params);

}  // namespace orfield::observe
