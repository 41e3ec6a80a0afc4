// Route-to-trajectory sanity (issue 16 item 8): how far a route lies from the driven trajectory
// and whether it runs the way the vehicle drove. A route translated kilometres away or driven
// backwards is not an input any method can be scored on: the runners refuse the first (with DTW,
// which would otherwise align it and score it) and warn about both, naming the distance.
// Map frame, metres.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "orfield/core/path.hpp"
#include "orfield/core/status.hpp"
#include "orfield/export.hpp"

namespace orfield::observe {

// A median pose-to-route distance above this is a route that does not belong to the trajectory
// (real OSM offsets are 3-8 m, a registration's median residual about 1 m).
inline constexpr double kMaxMedianRouteDistance_m = 50.0;
// A length-weighted mean cosine between the driving direction and the route's direction at the
// nearest segment below this is a reversed route.
inline constexpr double kReversedRouteCos = -0.5;

struct RouteFit {
  std::size_t samples = 0;         // trajectory points measured (evenly spaced, at most 256)
  double median_distance_m = 0.0;  // of each sampled point to the route polyline
  double max_distance_m = 0.0;
  double direction_cos = 1.0;  // mean cos(driving direction, route direction), 1 if unmoved
  double driven_m = 0.0;       // trajectory length
};

// The fit of `route` to `trajectory` (both map frame). Samples at most `max_samples` trajectory
// points, so its cost is max_samples x route points. samples == 0 when either path is empty.
ORFIELD_API RouteFit assessRouteFit(const core::Path& trajectory, const core::Path& route,
                                    std::size_t max_samples = 256);

// An error when the median distance exceeds kMaxMedianRouteDistance_m, naming `what` (e.g. the
// sequence), the median, the maximum and the threshold.
ORFIELD_API core::Status checkRouteDistance(const RouteFit& fit, const std::string& what);

// A warning text when the route runs against the driving direction (direction_cos below
// kReversedRouteCos after at least 5 m driven), naming `what` and the cosine; nullopt otherwise.
ORFIELD_API std::optional<std::string> routeDirectionWarning(const RouteFit& fit,
                                                             const std::string& what);

}  // namespace orfield::observe
