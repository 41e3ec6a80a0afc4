#include "orfield/sim/osm_noise.hpp"

#include <cmath>
#include <random>
#include <set>

namespace orfield::sim {

core::Status OsmNoiseParams::validate() const {
  auto bad = [](const std::string& k, double v, const std::string& r) {
    return core::invalidArgument("osm_noise." + k + " = " + std::to_string(v) + " is outside " + r);
  };
  if (!(offset_min_m >= 0 && offset_min_m <= offset_max_m))
    return bad("offset_min_m", offset_min_m, "[0, offset_max_m]");
  if (!(offset_max_m <= 50)) return bad("offset_max_m", offset_max_m, "[offset_min_m, 50]");
  if (!(rotation_max_deg >= 0 && rotation_max_deg <= 15))
    return bad("rotation_max_deg", rotation_max_deg, "[0, 15]");
  if (!(jitter_m >= 0 && jitter_m <= 10)) return bad("jitter_m", jitter_m, "[0, 10]");
  if (!(decimation_m >= 0 && decimation_m <= 200))
    return bad("decimation_m", decimation_m, "[0, 200]");
  if (!(missing_branch_probability >= 0 && missing_branch_probability <= 1))
    return bad("missing_branch_probability", missing_branch_probability, "[0, 1]");
  if (spurious_ways < 0 || spurious_ways > 1000)
    return bad("spurious_ways", spurious_ways, "[0, 1000]");
  if (!(centreline_shift_m >= 0 && centreline_shift_m <= 10))
    return bad("centreline_shift_m", centreline_shift_m, "[0, 10]");
  if (!(warp_m >= 0 && warp_m <= 50)) return bad("warp_m", warp_m, "[0, 50]");
  if (!(warp_wavelength_m >= 10 && warp_wavelength_m <= 100000))
    return bad("warp_wavelength_m", warp_wavelength_m, "[10, 100000]");
  return core::Status::ok();
}

core::Expected<OsmNoiseParams> osmNoiseParamsFromYaml(const YAML::Node& node,
                                                      const std::string& origin) {
  OsmNoiseParams p;
  if (!node) return p;
  if (!node.IsMap()) return core::invalidArgument(origin + ": osm_noise must be a map");
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    try {
      if (key == "offset_min_m")
        p.offset_min_m = kv.second.as<double>();
      else if (key == "offset_max_m")
        p.offset_max_m = kv.second.as<double>();
      else if (key == "rotation_max_deg")
        p.rotation_max_deg = kv.second.as<double>();
      else if (key == "jitter_m")
        p.jitter_m = kv.second.as<double>();
      else if (key == "decimation_m")
        p.decimation_m = kv.second.as<double>();
      else if (key == "missing_branch_probability")
        p.missing_branch_probability = kv.second.as<double>();
      else if (key == "spurious_ways")
        p.spurious_ways = kv.second.as<int>();
      else if (key == "centreline_shift_m")
        p.centreline_shift_m = kv.second.as<double>();
      else if (key == "warp_m")
        p.warp_m = kv.second.as<double>();
      else if (key == "warp_wavelength_m")
        p.warp_wavelength_m = kv.second.as<double>();
      else
        return core::invalidArgument(origin + ": unknown key osm_noise." + key);
    } catch (const YAML::Exception&) {
      return core::invalidArgument(origin + ": osm_noise." + key + " has the wrong type");
    }
  }
  ORFIELD_RETURN_IF_ERROR(p.validate().withContext(origin));
  return p;
}

namespace {

// Displacement field d(p) = sum_k a u_k cos(w_k . p + phi_k): smooth over the wavelength, RMS
// warp_m per axis (each mode adds a^2 / 2 to the mean square of the norm, split over two axes).
// Its own generator, so the other draws do not depend on whether the warp is on.
void applyWarp(const OsmNoiseParams& params, std::uint64_t seed, geo::RoadGraph* g) {
  std::mt19937_64 rng(seed ^ 0x3A9F0C1D5E7B2468ull);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  constexpr int kModes = OsmNoiseParams::kWarpModes;
  const double a = params.warp_m * std::sqrt(4.0 / kModes);
  struct Mode {
    Eigen::Vector2d u, w;
    double phase;
  };
  std::vector<Mode> modes;
  for (int k = 0; k < kModes; ++k) {
    const double du = 2 * M_PI * u01(rng), dw = 2 * M_PI * u01(rng);
    const double lambda = params.warp_wavelength_m * (0.5 + u01(rng));
    modes.push_back({Eigen::Vector2d(std::cos(du), std::sin(du)),
                     (2 * M_PI / lambda) * Eigen::Vector2d(std::cos(dw), std::sin(dw)),
                     2 * M_PI * u01(rng)});
  }
  for (auto& node : g->nodes) {
    Eigen::Vector2d d = Eigen::Vector2d::Zero();
    for (const Mode& m : modes) d += a * std::cos(m.w.dot(node.xy) + m.phase) * m.u;
    node.xy += d;
  }
}

}  // namespace

core::Path routeAlongWays(const geo::RoadGraph& graph, const std::vector<RouteLeg>& legs) {
  core::Path out;
  for (const RouteLeg& leg : legs) {
    if (leg.road >= graph.ways.size()) continue;
    std::vector<Eigen::Vector2d> pts = graph.polyline(graph.ways[leg.road]).points;
    if (!leg.forward) std::reverse(pts.begin(), pts.end());
    for (const auto& p : pts) {
      if (!out.points.empty() && (out.points.back() - p).norm() < 1e-6) continue;
      out.points.push_back(p);
    }
  }
  return out;
}

core::Expected<NoisyOsm> applyOsmNoise(const geo::RoadGraph& truth,
                                       const std::vector<RouteLeg>& legs,
                                       const OsmNoiseParams& params, std::uint64_t seed) {
  ORFIELD_RETURN_IF_ERROR(params.validate());
  std::mt19937_64 rng(seed ^ 0x51ED270B27ull);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  NoisyOsm out;
  out.graph = truth;
  geo::RoadGraph& g = out.graph;
  // Global rigid error about the centre of the route.
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  const core::Path truth_route = routeAlongWays(truth, legs);
  for (const auto& p : truth_route.points) centre += p;
  if (!truth_route.empty()) centre /= static_cast<double>(truth_route.size());
  out.offset_m = params.offset_min_m + (params.offset_max_m - params.offset_min_m) * u01(rng);
  const double dir = 2 * M_PI * u01(rng);
  out.rotation_deg = params.rotation_max_deg * (2 * u01(rng) - 1);
  const double th = out.rotation_deg * M_PI / 180.0;
  Eigen::Matrix2d rot;
  rot << std::cos(th), -std::sin(th), std::sin(th), std::cos(th);
  const Eigen::Vector2d offset = out.offset_m * Eigen::Vector2d(std::cos(dir), std::sin(dir));
  for (auto& node : g.nodes) {
    node.xy = rot * (node.xy - centre) + centre + offset +
              params.jitter_m * Eigen::Vector2d(gauss(rng), gauss(rng));
  }
  if (params.warp_m > 0) applyWarp(params, seed, &g);
  std::set<std::size_t> on_route;
  for (const auto& l : legs) on_route.insert(l.road);
  // Per-way centreline shift and decimation; shape nodes belong to one way each.
  for (std::size_t k = 0; k < g.ways.size(); ++k) {
    auto& w = g.ways[k];
    const double shift = params.centreline_shift_m * (2 * u01(rng) - 1);
    if (w.nodes.size() > 2) {
      const Eigen::Vector2d a = g.nodes[w.nodes.front()].xy, b = g.nodes[w.nodes.back()].xy;
      const Eigen::Vector2d t = (b - a).normalized(), nl(-t.y(), t.x());
      for (std::size_t i = 1; i + 1 < w.nodes.size(); ++i) g.nodes[w.nodes[i]].xy += nl * shift;
    }
    if (params.decimation_m > 0 && w.nodes.size() > 2) {
      std::vector<std::size_t> kept = {w.nodes.front()};
      for (std::size_t i = 1; i + 1 < w.nodes.size(); ++i) {
        if ((g.nodes[w.nodes[i]].xy - g.nodes[kept.back()].xy).norm() >= params.decimation_m) {
          kept.push_back(w.nodes[i]);
        }
      }
      kept.push_back(w.nodes.back());
      w.nodes = kept;
    }
  }
  out.route = routeAlongWays(g, legs);
  // Missing side branches (never a way of the route) and spurious service ways.
  std::vector<geo::RoadWay> ways;
  for (std::size_t k = 0; k < g.ways.size(); ++k) {
    if (!on_route.count(k) && u01(rng) < params.missing_branch_probability) continue;
    ways.push_back(g.ways[k]);
  }
  for (int s = 0; s < params.spurious_ways && !g.nodes.empty(); ++s) {
    const std::size_t from = rng() % g.nodes.size();
    const double a = 2 * M_PI * u01(rng), len = 20 + 40 * u01(rng);
    geo::RoadWay w;
    w.highway = "service";
    w.highway_class = geo::HighwayClass::kService;
    w.nodes.push_back(from);
    for (int i = 1; i <= 3; ++i) {
      g.nodes.push_back(
          {0, g.nodes[from].xy + len * i / 3.0 * Eigen::Vector2d(std::cos(a), std::sin(a))});
      w.nodes.push_back(g.nodes.size() - 1);
    }
    ways.push_back(std::move(w));
  }
  g.ways = std::move(ways);
  // Node ids: keep the truth's, number new ones after the largest.
  std::int64_t next = 1;
  for (const auto& node : g.nodes) next = std::max(next, node.osm_id + 1);
  for (auto& node : g.nodes)
    if (node.osm_id == 0) node.osm_id = next++;
  return out;
}

}  // namespace orfield::sim
