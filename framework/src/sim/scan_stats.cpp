#include "orfield/sim/scan_stats.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "orfield/sim/lidar.hpp"

namespace orfield::sim {

ScanStats computeScanStats(const core::PointCloud& cloud, double mount_height_m) {
  static const std::vector<double> elev = hdl64eElevationsDeg();
  ScanStats s;
  s.points = static_cast<double>(cloud.size());
  s.ring_fraction.assign(64, 0.0);
  s.range_fraction.assign(5, 0.0);
  s.intensity_fraction.assign(10, 0.0);
  if (cloud.empty()) return s;
  double ground = 0.0;
  for (const auto& p : cloud.points) {
    const double rxy = std::hypot(p.x, p.y);
    const double r = std::hypot(rxy, static_cast<double>(p.z));
    const double e = std::atan2(p.z, rxy) * 180.0 / M_PI;
    std::size_t ring = 0;
    double best = 1e9;
    for (std::size_t k = 0; k < elev.size(); ++k) {
      const double d = std::abs(elev[k] - e);
      if (d < best) best = d, ring = k;
    }
    s.ring_fraction[ring] += 1;
    const int rb = r < 10 ? 0 : r < 20 ? 1 : r < 40 ? 2 : r < 80 ? 3 : 4;
    s.range_fraction[static_cast<std::size_t>(rb)] += 1;
    if (rxy < 30 && std::abs(p.z + mount_height_m) < 0.25) ground += 1;
    const int ib = std::clamp(static_cast<int>(p.intensity * 10.f), 0, 9);
    s.intensity_fraction[static_cast<std::size_t>(ib)] += 1;
  }
  for (auto* v : {&s.ring_fraction, &s.range_fraction, &s.intensity_fraction}) {
    for (double& x : *v) x /= s.points;
  }
  s.ground_fraction = ground / s.points;
  for (int k = 0; k < 32; ++k)
    s.upper_block_fraction += s.ring_fraction[static_cast<std::size_t>(k)];
  return s;
}

ScanStats meanStats(const std::vector<ScanStats>& stats) {
  ScanStats m;
  m.ring_fraction.assign(64, 0.0);
  m.range_fraction.assign(5, 0.0);
  m.intensity_fraction.assign(10, 0.0);
  if (stats.empty()) return m;
  const double n = static_cast<double>(stats.size());
  for (const auto& s : stats) {
    m.points += s.points / n;
    m.ground_fraction += s.ground_fraction / n;
    m.upper_block_fraction += s.upper_block_fraction / n;
    for (std::size_t k = 0; k < 64; ++k) m.ring_fraction[k] += s.ring_fraction[k] / n;
    for (std::size_t k = 0; k < 5; ++k) m.range_fraction[k] += s.range_fraction[k] / n;
    for (std::size_t k = 0; k < 10; ++k) m.intensity_fraction[k] += s.intensity_fraction[k] / n;
  }
  return m;
}

double totalVariation(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0.0;
  for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) d += std::abs(a[k] - b[k]);
  return 0.5 * d;
}

std::string realismReport(const ScanStats& sim, const ScanStats& real) {
  std::string out = "| statistic | simulated | KITTI 00 |\n|---|---|---|\n";
  char buf[256];
  std::snprintf(buf, sizeof(buf), "| points per scan | %.0f | %.0f |\n", sim.points, real.points);
  out += buf;
  std::snprintf(buf, sizeof(buf), "| ground fraction | %.3f | %.3f |\n", sim.ground_fraction,
                real.ground_fraction);
  out += buf;
  std::snprintf(buf, sizeof(buf), "| upper-block (rings 0-31) fraction | %.3f | %.3f |\n",
                sim.upper_block_fraction, real.upper_block_fraction);
  out += buf;
  const char* rn[] = {"0-10", "10-20", "20-40", "40-80", "80+"};
  for (std::size_t k = 0; k < 5; ++k) {
    std::snprintf(buf, sizeof(buf), "| range %s m | %.3f | %.3f |\n", rn[k], sim.range_fraction[k],
                  real.range_fraction[k]);
    out += buf;
  }
  for (std::size_t k = 0; k < 10; ++k) {
    std::snprintf(buf, sizeof(buf), "| intensity %.1f-%.1f | %.3f | %.3f |\n", k / 10.0,
                  (k + 1) / 10.0, sim.intensity_fraction[k], real.intensity_fraction[k]);
    out += buf;
  }
  std::snprintf(buf, sizeof(buf),
                "| TV distance: rings / range / intensity | %.3f / %.3f / %.3f | |\n",
                totalVariation(sim.ring_fraction, real.ring_fraction),
                totalVariation(sim.range_fraction, real.range_fraction),
                totalVariation(sim.intensity_fraction, real.intensity_fraction));
  out += buf;
  return out;
}

}  // namespace orfield::sim
