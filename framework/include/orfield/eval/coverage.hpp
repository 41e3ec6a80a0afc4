// Coverage of the online test (the paper's "Online Testing"): the manually driven reference
// trajectory is resampled every `spacing_m` of arc length and de-duplicated (a point closer than
// `dedup_radius_m` to an already kept point is dropped, so a road driven twice, into a dead end
// and back, counts once). A kept point is covered when the driven trajectory, a polyline, passes
// within r of it (distance to its segments, not only its vertices); Coverage(r) = covered / kept,
// in [0, 1]. Map frame, metres. A non-finite point of the driven trajectory breaks the polyline
// there (put one between the pieces of a drive, e.g. at an intervention's jump); non-finite
// reference points are skipped. Uses a spatial grid: kilometres of both take milliseconds.
#pragma once

#include <vector>

#include "orfield/core/expected.hpp"
#include "orfield/core/path.hpp"
#include "orfield/core/status.hpp"
#include "orfield/export.hpp"

namespace orfield::eval {

struct ORFIELD_API DedupParams {
  double spacing_m = 1.0;       // resampling step along the reference's arc length [m], > 0
  double dedup_radius_m = 1.0;  // a point closer than this to a kept point is dropped [m], > 0

  core::Status validate() const;  // names the key at fault
};

// The de-duplicated reference points, in the reference's order. Neighbours exactly `spacing_m`
// apart are both kept when dedup_radius_m == spacing_m (the comparison has 1e-6 m of slack).
ORFIELD_API core::Expected<core::Path> deduplicateReference(const core::Path& reference,
                                                            const DedupParams& params = {});

// Per kept point, its distance to the driven polyline [m], or +infinity where it is farther
// than `cutoff_m` (or the driven trajectory has no finite point).
ORFIELD_API std::vector<double> distancesToDriven(const core::Path& kept_points,
                                                  const core::Path& driven, double cutoff_m);

// Coverage(r) in [0, 1]; 0 when there is no kept point or nothing driven, or r_m is not >= 0.
ORFIELD_API double coverageAt(const core::Path& kept_points, const core::Path& driven, double r_m);

// The radii r_min, r_min + step, ..., r_max [m] (both ends included, each computed as
// r_min + i step, the last one exactly r_max): 2.0 to 5.0 every 0.1 gives 31 radii. An error
// names the bad value (non-finite, r_min < 0, r_max < r_min, step <= 0, over 100000 radii).
ORFIELD_API core::Expected<std::vector<double>> coverageRadii(double r_min_m = 2.0,
                                                              double r_max_m = 5.0,
                                                              double step_m = 0.1);

// Coverage at each of coverageRadii(r_min_m, r_max_m, step_m), one distance query per point.
ORFIELD_API core::Expected<std::vector<double>> coverageCurve(const core::Path& kept_points,
                                                              const core::Path& driven,
                                                              double r_min_m = 2.0,
                                                              double r_max_m = 5.0,
                                                              double step_m = 0.1);

}  // namespace orfield::eval
