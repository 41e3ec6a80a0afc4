#include "orfield/geo/route_registration.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "orfield/geo/enu.hpp"

namespace orfield::geo {
namespace {

// Most offsets one clock search may try (at 1 s steps, 28 h of GPS track beyond the sequence).
constexpr double kMaxOffsetSteps = 1e5;

struct Pair {
  Eigen::Vector2d a;  // GPS, ENU
  Eigen::Vector2d b;  // pose
};

// Least-squares rigid 2-D transform b = R a + t.
core::Pose2 kabsch2d(const std::vector<Pair>& pairs, const std::vector<char>* use) {
  Eigen::Vector2d ca = Eigen::Vector2d::Zero(), cb = Eigen::Vector2d::Zero();
  double n = 0;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    if (use && !(*use)[i]) continue;
    ca += pairs[i].a;
    cb += pairs[i].b;
    n += 1;
  }
  if (n == 0) return {};
  ca /= n;
  cb /= n;
  double sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    if (use && !(*use)[i]) continue;
    const Eigen::Vector2d a = pairs[i].a - ca, b = pairs[i].b - cb;
    sxx += a.x() * b.x() + a.y() * b.y();
    sxy += a.x() * b.y() - a.y() * b.x();
  }
  core::Pose2 t;
  t.yaw = std::atan2(sxy, sxx);
  const Eigen::Vector2d tr = cb - t.rotation() * ca;
  t.x = tr.x();
  t.y = tr.y();
  return t;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  const std::size_t k =
      std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

struct Fit {
  core::Pose2 t;
  double median = std::numeric_limits<double>::infinity();
  double p90 = 0.0;
  std::size_t matched = 0;
};

class Aligner {
 public:
  Aligner(const std::vector<double>& gps_t, const std::vector<Eigen::Vector2d>& gps_xy,
          const std::vector<core::Pose3>& poses, const std::vector<double>& times)
      : gt_(gps_t), gxy_(gps_xy), poses_(poses), times_(times) {}

  // Robust fit with pose times shifted by `offset` on the GPS clock (relative to its start).
  Fit fit(double offset, int stride, double inlier_factor, double keep = 1.0) const {
    std::vector<Pair> pairs;
    for (std::size_t i = 0; i < poses_.size(); i += static_cast<std::size_t>(stride)) {
      const double t = gt_.front() + offset + times_[i];
      if (t < gt_.front() || t > gt_.back()) continue;
      const auto it = std::upper_bound(gt_.begin(), gt_.end(), t);
      const std::size_t k =
          std::min<std::size_t>(static_cast<std::size_t>(it - gt_.begin()), gt_.size() - 1);
      const std::size_t j = k == 0 ? 0 : k - 1;
      const double span = gt_[k] - gt_[j];
      const double w = span > 0 ? (t - gt_[j]) / span : 0.0;
      pairs.push_back({(1 - w) * gxy_[j] + w * gxy_[k], poses_[i].translation().head<2>()});
    }
    Fit out;
    out.matched = pairs.size();
    if (pairs.size() < 5) return out;
    std::vector<char> use(pairs.size(), 1);
    std::vector<double> r(pairs.size());
    for (int iter = 0; iter < 8; ++iter) {
      out.t = kabsch2d(pairs, &use);
      for (std::size_t i = 0; i < pairs.size(); ++i) {
        r[i] = (out.t.transform(pairs[i].a) - pairs[i].b).norm();
      }
      const double med = quantile(r, 0.5);
      const double cut = std::min(inlier_factor * med, quantile(r, keep)) + 1e-3;
      for (std::size_t i = 0; i < pairs.size(); ++i) use[i] = r[i] <= cut;
    }
    out.median = quantile(r, 0.5);
    out.p90 = quantile(r, 0.9);
    return out;
  }

 private:
  const std::vector<double>& gt_;
  const std::vector<Eigen::Vector2d>& gxy_;
  const std::vector<core::Pose3>& poses_;
  const std::vector<double>& times_;
};

// Closest point to `p` on the track polyline among segments whose times lie in [t0, t1].
Eigen::Vector2d closestOnTrack(const std::vector<double>& gt, const std::vector<Eigen::Vector2d>& g,
                               double t0, double t1, const Eigen::Vector2d& p) {
  std::size_t j = static_cast<std::size_t>(std::lower_bound(gt.begin(), gt.end(), t0) - gt.begin());
  if (j > 0) --j;
  Eigen::Vector2d best = g[std::min(j, g.size() - 1)];
  double best_d = (best - p).squaredNorm();
  for (; j + 1 < g.size() && gt[j] <= t1; ++j) {
    const Eigen::Vector2d d = g[j + 1] - g[j];
    const double len2 = d.squaredNorm();
    const double u = len2 > 0 ? std::clamp((p - g[j]).dot(d) / len2, 0.0, 1.0) : 0.0;
    const Eigen::Vector2d q = g[j] + u * d;
    const double dist = (q - p).squaredNorm();
    if (dist < best_d) {
      best_d = dist;
      best = q;
    }
  }
  return best;
}

// Cross-track residuals of every pose against the track under transform t.
Fit crossTrack(const std::vector<double>& gt, const std::vector<Eigen::Vector2d>& gxy,
               const std::vector<core::Pose3>& poses, const std::vector<double>& times,
               double offset, const core::Pose2& t, double window_s) {
  std::vector<Eigen::Vector2d> g(gxy.size());
  for (std::size_t k = 0; k < gxy.size(); ++k) g[k] = t.transform(gxy[k]);
  std::vector<double> r;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const double tc = gt.front() + offset + times[i];
    if (tc < gt.front() || tc > gt.back()) continue;
    const Eigen::Vector2d p = poses[i].translation().head<2>();
    r.push_back((closestOnTrack(gt, g, tc - window_s, tc + window_s, p) - p).norm());
  }
  Fit out;
  out.t = t;
  out.matched = r.size();
  if (r.empty()) return out;
  out.median = quantile(r, 0.5);
  out.p90 = quantile(r, 0.9);
  return out;
}

// Point-to-track refinement: pairs each pose with the closest track point (in pose coordinates,
// within +-window_s of its matched time), refits on the best `keep` fraction. The residual is the
// cross-track distance, what a route's lateral error is made of; along-track GPS timing jitter
// does not count.
Fit refineCrossTrack(const std::vector<double>& gt, const std::vector<Eigen::Vector2d>& gxy,
                     const std::vector<core::Pose3>& poses, const std::vector<double>& times,
                     double offset, core::Pose2 t, double window_s, double keep) {
  Fit out;
  std::vector<Eigen::Vector2d> g(gxy.size());
  std::vector<double> r;
  for (int iter = 0; iter < 8; ++iter) {
    for (std::size_t k = 0; k < gxy.size(); ++k) g[k] = t.transform(gxy[k]);
    const core::Pose2 inv = t.inverse();
    std::vector<Pair> pairs;
    r.clear();
    for (std::size_t i = 0; i < poses.size(); ++i) {
      const double tc = gt.front() + offset + times[i];
      if (tc < gt.front() || tc > gt.back()) continue;
      const Eigen::Vector2d p = poses[i].translation().head<2>();
      const Eigen::Vector2d q = closestOnTrack(gt, g, tc - window_s, tc + window_s, p);
      pairs.push_back({inv.transform(q), p});
      r.push_back((q - p).norm());
    }
    out.matched = pairs.size();
    if (pairs.size() < 5) return out;
    const double cut = quantile(r, keep);
    std::vector<char> use(pairs.size());
    for (std::size_t i = 0; i < pairs.size(); ++i) use[i] = r[i] <= cut;
    t = kabsch2d(pairs, &use);
  }
  out.t = t;
  out.median = quantile(r, 0.5);
  out.p90 = quantile(r, 0.9);
  return out;
}

// The time-offset searches step over the overlap of the two clocks: a far-off timestamp (one
// GPS sample or pose time years away) makes that range input-sized. Refused past a bound, with
// the widest gap between GPS samples named (usually the culprit).
core::Status checkSearchSize(const std::vector<double>& gt, const std::vector<double>& times_s,
                             double lo, double hi, const RegistrationParams& params) {
  const double coarse = (hi - lo) / params.coarse_step_s;
  const double fine = 4.0 * params.coarse_step_s / params.fine_step_s;
  if (std::isfinite(coarse) && coarse <= kMaxOffsetSteps && fine <= kMaxOffsetSteps) {
    return core::Status::ok();
  }
  std::size_t gap = 1;
  for (std::size_t i = 1; i < gt.size(); ++i) {
    if (gt[i] - gt[i - 1] > gt[gap] - gt[gap - 1]) gap = i;
  }
  return core::invalidArgument(
      "the clock-offset search would try " + std::to_string(std::max(coarse, fine)) +
      " offsets (limit " + std::to_string(static_cast<long>(kMaxOffsetSteps)) +
      "): GPS track spans " + std::to_string(gt.back() - gt.front()) + " s, poses " +
      std::to_string(times_s.back() - times_s.front()) + " s; the widest gap is " +
      std::to_string(gt[gap] - gt[gap - 1]) + " s before GPS sample " + std::to_string(gap) +
      " (time " + std::to_string(gt[gap]) + " s): remove far-off timestamps, or raise " +
      "coarse_step_s / fine_step_s");
}

double extentFromFirst(const std::vector<Eigen::Vector2d>& xy) {
  double e = 0.0;
  for (const Eigen::Vector2d& p : xy) e = std::max(e, (p - xy.front()).norm());
  return e;
}

// A GPS track that does not move cannot fix the rotation: every rotation fits it equally badly
// (a stationary track registered with a 231 m residual, issue 16 item 8).
core::Status checkTrackMoves(const std::vector<Eigen::Vector2d>& gxy,
                             const std::vector<core::Pose3>& poses) {
  std::vector<Eigen::Vector2d> pxy;
  for (const core::Pose3& p : poses) pxy.push_back(p.translation().head<2>());
  const double track = extentFromFirst(gxy), driven = extentFromFirst(pxy);
  if (track >= kMinTrackExtent_m || driven <= kMinTrackExtent_m) return core::Status::ok();
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "the GPS track is stationary: its %zu samples stay within %.2f m of the first "
                "while the poses move %.1f m (a track must move at least %.0f m to be registered)",
                gxy.size(), track, driven, kMinTrackExtent_m);
  return core::invalidArgument(buf);
}

core::Status checkResidual(const Fit& best) {
  if (best.median <= kMaxMedianResidual_m) return core::Status::ok();
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "registration failed: the median cross-track residual is %.1f m (p90 %.1f m) over "
                "%zu poses, more than %.0f m: the GPS track does not follow these poses (another "
                "drive, or a stationary or broken track?)",
                best.median, best.p90, best.matched, kMaxMedianResidual_m);
  return core::failedPrecondition(buf);
}

// The route CSV in the pose frame, resampled. A route point more than kMaxRouteSegment_m from the
// previous one is an error naming it: resampled at 0.5 m, one far-off vertex made a 725 MB file.
core::Expected<core::Path> carryRoute(const std::vector<io::GpsSample>& route, const LocalEnu& enu,
                                      const core::Pose2& t, double resample_m) {
  core::Path raw;
  for (std::size_t i = 0; i < route.size(); ++i) {
    const io::GpsSample& s = route[i];
    ORFIELD_RETURN_IF_ERROR(checkLatLon(s.lat_deg, s.lon_deg, "route point"));
    const Eigen::Vector2d p = t.transform(enu.toXY(s.lat_deg, s.lon_deg));
    if (!raw.points.empty() && (p - raw.points.back()).norm() > kMaxRouteSegment_m) {
      char buf[256];
      std::snprintf(buf, sizeof buf,
                    "route point %zu (lat %.7f, lon %.7f) is %.1f m from the previous one, more "
                    "than %.0f m: a far-off vertex?",
                    i, s.lat_deg, s.lon_deg, (p - raw.points.back()).norm(), kMaxRouteSegment_m);
      return core::invalidArgument(buf);
    }
    if (raw.points.empty() || (p - raw.points.back()).norm() > 1e-6) raw.points.push_back(p);
  }
  if (raw.points.size() < 2) return core::invalidArgument("route has fewer than 2 distinct points");
  return core::resampleByArcLength(raw, resample_m);
}

}  // namespace

core::Status RegistrationParams::validate() const {
  if (!(coarse_step_s > 0.0))
    return core::invalidArgument("coarse_step_s = " + std::to_string(coarse_step_s) +
                                 " must be > 0");
  if (!(fine_step_s > 0.0 && fine_step_s <= coarse_step_s))
    return core::invalidArgument("fine_step_s = " + std::to_string(fine_step_s) +
                                 " must be in (0, coarse_step_s]");
  if (!(inlier_factor >= 1.0))
    return core::invalidArgument("inlier_factor = " + std::to_string(inlier_factor) +
                                 " must be >= 1");
  if (!(resample_m > 0.0))
    return core::invalidArgument("resample_m = " + std::to_string(resample_m) + " must be > 0");
  if (!(window_s > 0.0))
    return core::invalidArgument("window_s = " + std::to_string(window_s) + " must be > 0");
  if (!(keep_fraction > 0.1 && keep_fraction <= 1.0))
    return core::invalidArgument("keep_fraction = " + std::to_string(keep_fraction) +
                                 " must be in (0.1, 1]");
  if (coarse_stride < 1)
    return core::invalidArgument("coarse_stride = " + std::to_string(coarse_stride) +
                                 " must be >= 1");
  return core::Status::ok();
}

core::Expected<RegistrationResult> registerRoute(const std::vector<io::GpsSample>& track,
                                                 const std::vector<io::GpsSample>& route,
                                                 const std::vector<core::Pose3>& poses,
                                                 const std::vector<double>& times_s,
                                                 const RegistrationParams& params) {
  ORFIELD_RETURN_IF_ERROR(params.validate());
  if (track.size() < 10)
    return core::invalidArgument("GPS track has " + std::to_string(track.size()) +
                                 " samples; at least 10 needed");
  if (route.size() < 2)
    return core::invalidArgument("route has " + std::to_string(route.size()) +
                                 " points; at least 2 needed");
  if (poses.size() < 10 || poses.size() != times_s.size()) {
    return core::invalidArgument("poses (" + std::to_string(poses.size()) + ") and times (" +
                                 std::to_string(times_s.size()) +
                                 ") must be equally many, at least 10");
  }
  for (std::size_t i = 1; i < track.size(); ++i) {
    if (!(track[i].time_s > track[i - 1].time_s)) {
      return core::invalidArgument("GPS track time does not increase at sample " +
                                   std::to_string(i) + " (" + std::to_string(track[i].time_s) +
                                   " s); a route file "
                                   "(time 0) was given as the track?");
    }
  }
  auto enu = LocalEnu::create(track.front().lat_deg, track.front().lon_deg);
  if (!enu) return enu.status();
  std::vector<double> gt;
  std::vector<Eigen::Vector2d> gxy;
  for (const auto& s : track) {
    gt.push_back(s.time_s);
    gxy.push_back(enu->toXY(s.lat_deg, s.lon_deg));
  }
  ORFIELD_RETURN_IF_ERROR(checkTrackMoves(gxy, poses));
  const double gps_span = gt.back() - gt.front();
  const double seq_span = times_s.back() - times_s.front();
  // Offsets that keep most of the sequence inside the track (10 % may hang over either end).
  const double lo = -0.1 * seq_span, hi = std::max(lo, gps_span - 0.9 * seq_span);
  ORFIELD_RETURN_IF_ERROR(checkSearchSize(gt, times_s, lo, hi, params));
  Aligner aligner(gt, gxy, poses, times_s);
  Fit best;
  double best_offset = 0.0;
  // Both searches also count their steps: `off += step` stops moving once |off| dwarfs the step.
  const auto coarse_steps = static_cast<std::size_t>((hi - lo) / params.coarse_step_s) + 1;
  std::size_t step = 0;
  for (double off = lo; off <= hi + 1e-9 && step <= coarse_steps;
       off += params.coarse_step_s, ++step) {
    Fit f = aligner.fit(off, params.coarse_stride, params.inlier_factor);
    if (f.matched > 0 && f.median < best.median) {
      best = f;
      best_offset = off;
    }
  }
  if (!std::isfinite(best.median)) {
    return core::failedPrecondition("the GPS track's time span (" + std::to_string(gps_span) +
                                    " s) does not overlap the poses' (" + std::to_string(seq_span) +
                                    " s)");
  }
  // Least median: among time-matched trimmed fits around the coarse optimum, keep the one whose
  // median cross-track residual is smallest, then try to improve it point-to-track.
  const double centre = best_offset;
  const double time_matched_median = best.median;
  Fit chosen = crossTrack(gt, gxy, poses, times_s, best_offset, best.t, params.window_s);
  const auto fine_steps =
      static_cast<std::size_t>(4 * params.coarse_step_s / params.fine_step_s) + 1;
  step = 0;
  for (double off = centre - 2 * params.coarse_step_s;
       off <= centre + 2 * params.coarse_step_s && step <= fine_steps;
       off += params.fine_step_s, ++step) {
    Fit f = aligner.fit(off, 2, params.inlier_factor, params.keep_fraction);
    if (f.matched * 4 < poses.size()) continue;
    Fit c = crossTrack(gt, gxy, poses, times_s, off, f.t, params.window_s);
    if (c.matched * 2 >= poses.size() && c.median < chosen.median) {
      chosen = c;
      best_offset = off;
    }
  }
  Fit refined = refineCrossTrack(gt, gxy, poses, times_s, best_offset, chosen.t, params.window_s,
                                 params.keep_fraction);
  if (refined.median < chosen.median) chosen = refined;
  best = chosen;
  ORFIELD_RETURN_IF_ERROR(checkResidual(best));

  RegistrationResult out;
  out.enu_to_poses = best.t;
  out.time_offset_s = best_offset;
  out.median_residual_m = best.median;
  out.p90_residual_m = best.p90;
  out.matched = best.matched;
  out.time_matched_median_m = time_matched_median;
  auto carried = carryRoute(route, *enu, best.t, params.resample_m);
  if (!carried) return carried.status();
  out.route = std::move(carried.value());
  return out;
}

}  // namespace orfield::geo
