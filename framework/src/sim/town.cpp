#include "orfield/sim/town.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <set>

namespace orfield::sim {
namespace {

core::Status outOfRange(const std::string& key, double value, const std::string& range) {
  return core::invalidArgument("town." + key + " = " + std::to_string(value) + " is outside " +
                               range);
}

struct UnionFind {
  std::vector<std::size_t> p;
  explicit UnionFind(std::size_t n) : p(n) { std::iota(p.begin(), p.end(), 0); }
  std::size_t find(std::size_t x) { return p[x] == x ? x : p[x] = find(p[x]); }
  bool unite(std::size_t a, std::size_t b) {
    a = find(a);
    b = find(b);
    if (a == b) return false;
    p[a] = b;
    return true;
  }
};

double segDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  const double l2 = d.squaredNorm();
  const double u = l2 > 0 ? std::clamp((p - a).dot(d) / l2, 0.0, 1.0) : 0.0;
  return (a + u * d - p).norm();
}

}  // namespace

core::Status TownParams::validate() const {
  if (style != "european" && style != "suburban") {
    return core::invalidArgument("town.style = '" + style + "' is not one of european, suburban");
  }
  if (!(size_m >= 60 && size_m <= 2000)) return outOfRange("size_m", size_m, "[60, 2000]");
  if (!(block_m >= 30 && block_m <= 400)) return outOfRange("block_m", block_m, "[30, 400]");
  if (!(junction_jitter_m >= 0 && junction_jitter_m <= block_m / 4))
    return outOfRange("junction_jitter_m", junction_jitter_m, "[0, block_m/4]");
  if (!(lane_width_m >= 2.5 && lane_width_m <= 4.5))
    return outOfRange("lane_width_m", lane_width_m, "[2.5, 4.5]");
  if (lanes_min < 1 || lanes_min > 3)
    return outOfRange("lanes_min", lanes_min, "[1, 3] (lanes per direction)");
  if (lanes_max < lanes_min || lanes_max > 3)
    return outOfRange("lanes_max", lanes_max, "[lanes_min, 3]");
  if (roundabouts < 0 || roundabouts > 8) return outOfRange("roundabouts", roundabouts, "[0, 8]");
  if (!(roundabout_radius_m >= 8.0 && roundabout_radius_m <= block_m / 3.0))
    return outOfRange("roundabout_radius_m", roundabout_radius_m, "[8, block_m/3]");
  for (auto [k, v] : {std::pair{"oneway_probability", oneway_probability},
                      {"parking_probability", parking_probability},
                      {"edge_drop_probability", edge_drop_probability},
                      {"diagonal_probability", diagonal_probability},
                      {"curve_probability", curve_probability},
                      {"building_gap_probability", building_gap_probability},
                      {"fence_probability", fence_probability},
                      {"parked_car_probability", parked_car_probability},
                      {"grass_fraction", grass_fraction}}) {
    if (!(v >= 0.0 && v <= 1.0)) return outOfRange(k, v, "[0, 1]");
  }
  if (edge_drop_probability > 0.5)
    return outOfRange("edge_drop_probability", edge_drop_probability, "[0, 0.5]");
  if (!(curb_height_m >= 0.10 && curb_height_m <= 0.20))
    return outOfRange("curb_height_m", curb_height_m, "[0.10, 0.20]");
  if (!(sidewalk_width_m >= 1.0 && sidewalk_width_m <= 6.0))
    return outOfRange("sidewalk_width_m", sidewalk_width_m, "[1, 6]");
  if (!(parking_width_m >= 1.8 && parking_width_m <= 3.0))
    return outOfRange("parking_width_m", parking_width_m, "[1.8, 3]");
  if (!(setback_min_m >= 0 && setback_max_m >= setback_min_m && setback_max_m <= 30))
    return outOfRange("setback_max_m", setback_max_m, "[setback_min_m, 30]");
  if (!(building_height_min_m >= 2.5 && building_height_max_m >= building_height_min_m &&
        building_height_max_m <= 100))
    return outOfRange("building_height_max_m", building_height_max_m,
                      "[building_height_min_m, 100]");
  if (!(building_depth_m >= 4 && building_depth_m <= 40))
    return outOfRange("building_depth_m", building_depth_m, "[4, 40]");
  if (!(tree_spacing_m == 0 || (tree_spacing_m >= 3 && tree_spacing_m <= 200)))
    return outOfRange("tree_spacing_m", tree_spacing_m, "0 or [3, 200]");
  if (!(pole_spacing_m == 0 || (pole_spacing_m >= 5 && pole_spacing_m <= 500)))
    return outOfRange("pole_spacing_m", pole_spacing_m, "0 or [5, 500]");
  if (!(curve_bulge_m >= 0 && curve_bulge_m <= block_m / 2))
    return outOfRange("curve_bulge_m", curve_bulge_m, "[0, block_m/2]");
  if (!(slope_percent >= 0 && slope_percent <= 8))
    return outOfRange("slope_percent", slope_percent, "[0, 8]");
  if (!(ground_cell_m >= 0.2 && ground_cell_m <= 2.0))
    return outOfRange("ground_cell_m", ground_cell_m, "[0.2, 2]");
  return core::Status::ok();
}

core::Expected<TownParams> townParamsFromYaml(const YAML::Node& node, const std::string& origin) {
  TownParams p;
  if (!node) return p;
  if (!node.IsMap()) return core::invalidArgument(origin + ": town must be a map");
  std::map<std::string, double*> doubles = {
      {"size_m", &p.size_m},
      {"block_m", &p.block_m},
      {"junction_jitter_m", &p.junction_jitter_m},
      {"lane_width_m", &p.lane_width_m},
      {"oneway_probability", &p.oneway_probability},
      {"parking_probability", &p.parking_probability},
      {"parking_width_m", &p.parking_width_m},
      {"sidewalk_width_m", &p.sidewalk_width_m},
      {"curb_height_m", &p.curb_height_m},
      {"edge_drop_probability", &p.edge_drop_probability},
      {"diagonal_probability", &p.diagonal_probability},
      {"curve_probability", &p.curve_probability},
      {"curve_bulge_m", &p.curve_bulge_m},
      {"roundabout_radius_m", &p.roundabout_radius_m},
      {"setback_min_m", &p.setback_min_m},
      {"setback_max_m", &p.setback_max_m},
      {"building_gap_probability", &p.building_gap_probability},
      {"building_height_min_m", &p.building_height_min_m},
      {"building_height_max_m", &p.building_height_max_m},
      {"building_depth_m", &p.building_depth_m},
      {"tree_spacing_m", &p.tree_spacing_m},
      {"pole_spacing_m", &p.pole_spacing_m},
      {"fence_probability", &p.fence_probability},
      {"parked_car_probability", &p.parked_car_probability},
      {"slope_percent", &p.slope_percent},
      {"grass_fraction", &p.grass_fraction},
      {"ground_cell_m", &p.ground_cell_m}};
  std::map<std::string, int*> ints = {
      {"lanes_min", &p.lanes_min}, {"lanes_max", &p.lanes_max}, {"roundabouts", &p.roundabouts}};
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    try {
      if (key == "style") {
        p.style = kv.second.as<std::string>();
      } else if (auto d = doubles.find(key); d != doubles.end()) {
        *d->second = kv.second.as<double>();
      } else if (auto i = ints.find(key); i != ints.end()) {
        *i->second = kv.second.as<int>();
      } else {
        return core::invalidArgument(origin + ": unknown key town." + key);
      }
    } catch (const YAML::Exception&) {
      return core::invalidArgument(origin + ": town." + key + " = '" +
                                   (kv.second.IsScalar() ? kv.second.Scalar() : std::string("?")) +
                                   "' has the wrong type");
    }
  }
  ORFIELD_RETURN_IF_ERROR(p.validate().withContext(origin));
  return p;
}

void TownMesh::addBox(const Eigen::Vector3f& c, const Eigen::Vector3f& h, float yaw,
                      std::uint16_t lab, float refl, bool bottom) {
  const float cs = std::cos(yaw), sn = std::sin(yaw);
  const int base = static_cast<int>(vertices.size());
  for (int k = 0; k < 8; ++k) {
    const float x = (k & 1 ? 1.f : -1.f) * h.x(), y = (k & 2 ? 1.f : -1.f) * h.y(),
                z = (k & 4 ? 1.f : -1.f) * h.z();
    vertices.emplace_back(c.x() + cs * x - sn * y, c.y() + sn * x + cs * y, c.z() + z);
  }
  static const int kQuads[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1},
                                   {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
  for (int f = 0; f < 6; ++f) {
    if (f == 0 && !bottom) continue;
    const int* q = kQuads[f];
    triangles.emplace_back(base + q[0], base + q[1], base + q[2]);
    triangles.emplace_back(base + q[0], base + q[2], base + q[3]);
    labels.push_back(lab);
    labels.push_back(lab);
    reflectance.push_back(refl);
    reflectance.push_back(refl);
  }
}

double Town::groundZ(double x, double y) const {
  const double s = params.slope_percent / 100.0;
  return s * 0.6 * x + s * 0.3 * y + 0.8 * std::sin(x / 90.0) * std::cos(y / 110.0) * s * 10.0;
}

std::uint16_t Town::groundLabelAt(double x, double y) const {
  const int c = static_cast<int>(std::floor((x - raster_origin.x()) / params.ground_cell_m));
  const int r = static_cast<int>(std::floor((y - raster_origin.y()) / params.ground_cell_m));
  if (c < 0 || r < 0 || c >= raster_w || r >= raster_h) return label::kTerrain;
  return ground_label[static_cast<std::size_t>(r) * raster_w + c];
}

bool Town::drivable(double x, double y) const {
  const auto l = groundLabelAt(x, y);
  return l == label::kRoad || l == label::kParking;
}

bool Town::occupiedAt(double x, double y) const {
  const int c = static_cast<int>(std::floor((x - raster_origin.x()) / params.ground_cell_m));
  const int r = static_cast<int>(std::floor((y - raster_origin.y()) / params.ground_cell_m));
  if (c < 0 || r < 0 || c >= raster_w || r >= raster_h) return false;
  return occupied[static_cast<std::size_t>(r) * raster_w + c] != 0;
}

geo::RoadGraph Town::toRoadGraph(double anchor_lat, double anchor_lon) const {
  geo::RoadGraph g;
  g.anchor_lat_deg = anchor_lat;
  g.anchor_lon_deg = anchor_lon;
  for (std::size_t i = 0; i < junctions.size(); ++i) {
    g.nodes.push_back({static_cast<std::int64_t>(i + 1), junctions[i]});
  }
  std::int64_t next_id = static_cast<std::int64_t>(junctions.size()) + 1;
  for (std::size_t k = 0; k < roads.size(); ++k) {
    const TownRoad& r = roads[k];
    geo::RoadWay w;
    w.osm_id = static_cast<std::int64_t>(k + 1);
    const int lanes = r.lanes_forward + r.lanes_backward;
    w.highway = lanes >= 4 ? "secondary" : (lanes >= 3 ? "tertiary" : "residential");
    w.highway_class =
        lanes >= 4 ? geo::HighwayClass::kSecondary
                   : (lanes >= 3 ? geo::HighwayClass::kTertiary : geo::HighwayClass::kResidential);
    w.lanes = lanes;
    w.oneway = r.lanes_backward == 0;
    w.nodes.push_back(r.from);
    // Shape points every ~5 m between the junctions.
    for (std::size_t i = 2; i + 2 < r.centreline.size(); i += 3) {
      g.nodes.push_back({next_id++, r.centreline.points[i]});
      w.nodes.push_back(g.nodes.size() - 1);
    }
    w.nodes.push_back(r.to);
    g.ways.push_back(std::move(w));
  }
  return g;
}

namespace {

// The town's one random stream: every draw of the build goes through it, in build order.
struct TownRandom {
  explicit TownRandom(std::uint64_t seed) : rng(seed) {}
  double unit() { return u01(rng); }
  double uniform(double a, double b) { return a + (b - a) * u01(rng); }
  std::mt19937_64 rng;
  std::uniform_real_distribution<double> u01{0.0, 1.0};
};

// The n x n junction grid; junctions appended after it (the dead end, ring entries) are extras.
struct JunctionGrid {
  int n = 2;
  double spacing = 0.0;
  std::size_t id(int i, int j) const { return static_cast<std::size_t>(j * n + i); }
  std::size_t centre() const { return id(n / 2, n / 2); }
  bool isExtra(std::size_t k) const { return k >= static_cast<std::size_t>(n * n); }
};

struct Edge {
  std::size_t a, b;
  bool keep;
};

// A one-way ring around a former junction and the junctions where its roads now end.
struct Ring {
  Eigen::Vector2d centre;
  std::vector<std::pair<double, std::size_t>> entries;  // (angle, junction)
};

// Junctions on a jittered grid; the border junctions stay on the square.
JunctionGrid placeJunctions(const TownParams& params, TownRandom& random, Town* town) {
  const double half = params.size_m / 2;
  JunctionGrid grid;
  grid.n = std::max(2, static_cast<int>(std::round(params.size_m / params.block_m)) + 1);
  grid.spacing = params.size_m / (grid.n - 1);
  const int n = grid.n;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const bool border = i == 0 || j == 0 || i == n - 1 || j == n - 1;
      const double jit = border ? 0.0 : params.junction_jitter_m;
      town->junctions.emplace_back(-half + i * grid.spacing + random.uniform(-jit, jit),
                                   -half + j * grid.spacing + random.uniform(-jit, jit));
    }
  }
  return grid;
}

// The grid's edges to the right and up, each dropped at random, and random diagonals.
std::vector<Edge> drawGridEdges(const JunctionGrid& grid, const TownParams& params,
                                TownRandom& random) {
  const int n = grid.n;
  std::vector<Edge> edges;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      if (i + 1 < n)
        edges.push_back(
            {grid.id(i, j), grid.id(i + 1, j), random.unit() >= params.edge_drop_probability});
      if (j + 1 < n)
        edges.push_back(
            {grid.id(i, j), grid.id(i, j + 1), random.unit() >= params.edge_drop_probability});
      if (i + 1 < n && j + 1 < n && random.unit() < params.diagonal_probability) {
        edges.push_back({grid.id(i, j), grid.id(i + 1, j + 1), true});
      }
    }
  }
  return edges;
}

// Keep the graph connected: re-add dropped edges that join components.
void reconnectDroppedEdges(std::size_t junction_count, std::vector<Edge>* edges) {
  UnionFind uf(junction_count);
  for (auto& e : *edges)
    if (e.keep) uf.unite(e.a, e.b);
  for (auto& e : *edges)
    if (!e.keep && uf.unite(e.a, e.b)) e.keep = true;
}

std::vector<int> keptDegrees(const std::vector<Edge>& edges, std::size_t junction_count) {
  std::vector<int> degree(junction_count, 0);
  for (auto& e : edges)
    if (e.keep) ++degree[e.a], ++degree[e.b];
  return degree;
}

// One guaranteed dead end: a stub from the centre junction into its block. Returns its junction.
std::size_t addDeadEnd(const JunctionGrid& grid, Town* town, std::vector<Edge>* edges) {
  const std::size_t a = grid.centre();
  const Eigen::Vector2d dir = Eigen::Vector2d(1, 1).normalized();
  town->junctions.push_back(town->junctions[a] + dir * grid.spacing * 0.38);
  edges->push_back({a, town->junctions.size() - 1, true});
  return town->junctions.size() - 1;
}

// Roundabouts: an inner junction with three or more roads (`degree`, before the dead end)
// becomes a one-way ring; each road now ends at its entry point on the ring, and ring arcs join
// consecutive entries (CCW, as right-hand traffic drives them).
std::vector<Ring> placeRoundabouts(const JunctionGrid& grid, const std::vector<int>& degree,
                                   const TownParams& params, TownRandom& random, Town* town,
                                   std::vector<Edge>* edges) {
  std::vector<Ring> rings;
  if (params.roundabouts <= 0) return rings;  // no draws: towns without rings stay as they were
  const int n = grid.n;
  std::vector<std::size_t> eligible;
  for (int j = 1; j + 1 < n; ++j) {
    for (int i = 1; i + 1 < n; ++i) {
      if (grid.id(i, j) != grid.centre() && degree[grid.id(i, j)] >= 3)
        eligible.push_back(grid.id(i, j));
    }
  }
  std::shuffle(eligible.begin(), eligible.end(), random.rng);
  std::vector<bool> blocked(town->junctions.size(), false);
  for (std::size_t c : eligible) {
    if (static_cast<int>(rings.size()) >= params.roundabouts) break;
    if (blocked[c]) continue;
    Ring ring{town->junctions[c], {}};
    for (auto& e : *edges) {
      if (!e.keep || (e.a != c && e.b != c)) continue;
      const std::size_t other = e.a == c ? e.b : e.a;
      blocked[other] = true;  // no ring next to a ring
      const Eigen::Vector2d dir = (town->junctions[other] - ring.centre).normalized();
      town->junctions.push_back(ring.centre + params.roundabout_radius_m * dir);
      const std::size_t entry = town->junctions.size() - 1;
      (e.a == c ? e.a : e.b) = entry;
      ring.entries.emplace_back(std::atan2(dir.y(), dir.x()), entry);
    }
    std::sort(ring.entries.begin(), ring.entries.end());
    rings.push_back(std::move(ring));
  }
  return rings;
}

// The road of a kept edge: a quadratic Bezier centreline, bulged at random unless it runs along
// the border or touches an extra junction, then its lanes, one-way and parking drawn.
TownRoad gridRoad(const Edge& e, const JunctionGrid& grid, std::size_t dead_end,
                  const TownParams& params, const Town& town, TownRandom& random) {
  const double half = params.size_m / 2;
  TownRoad r;
  r.from = e.a;
  r.to = e.b;
  const Eigen::Vector2d pa = town.junctions[e.a], pb = town.junctions[e.b];
  const Eigen::Vector2d d = pb - pa;
  const Eigen::Vector2d nrm(-d.y() / d.norm(), d.x() / d.norm());
  const bool border_edge = std::abs(pa.x()) > half - 1 && std::abs(pb.x() - pa.x()) < 1;
  double bulge = 0.0;
  if (!border_edge && !grid.isExtra(e.a) && !grid.isExtra(e.b) &&
      random.unit() < params.curve_probability) {
    bulge = random.uniform(-params.curve_bulge_m, params.curve_bulge_m);
  }
  const Eigen::Vector2d ctrl = 0.5 * (pa + pb) + nrm * 2.0 * bulge;
  const int samples = std::max(2, static_cast<int>(d.norm() / 2.0));
  for (int s = 0; s <= samples; ++s) {
    const double t = static_cast<double>(s) / samples;
    r.centreline.points.push_back((1 - t) * (1 - t) * pa + 2 * (1 - t) * t * ctrl + t * t * pb);
  }
  const int lanes = params.lanes_min +
                    static_cast<int>(random.unit() * (params.lanes_max - params.lanes_min + 1));
  r.lanes_forward = std::min(lanes, params.lanes_max);
  r.lanes_backward = random.unit() < params.oneway_probability ? 0 : r.lanes_forward;
  if (e.b == dead_end) r.lanes_backward = r.lanes_forward;  // dead end: two-way
  r.parking_left = random.unit() < params.parking_probability;
  r.parking_right = random.unit() < params.parking_probability;
  return r;
}

// The arcs of each ring, one-way and two lanes wide, from each entry to the next CCW.
void addRingRoads(const std::vector<Ring>& rings, const TownParams& params, Town* town) {
  for (const Ring& ring : rings) {
    for (std::size_t k = 0; k < ring.entries.size(); ++k) {
      const auto [a0, from] = ring.entries[k];
      const auto [a1_raw, to] = ring.entries[(k + 1) % ring.entries.size()];
      const double a1 = a1_raw <= a0 ? a1_raw + 2.0 * M_PI : a1_raw;
      TownRoad r;
      r.from = from;
      r.to = to;
      const int samples =
          std::max(4, static_cast<int>(params.roundabout_radius_m * (a1 - a0) / 2.0));
      for (int i = 0; i <= samples; ++i) {
        const double a = a0 + (a1 - a0) * i / samples;
        r.centreline.points.push_back(ring.centre + params.roundabout_radius_m *
                                                        Eigen::Vector2d(std::cos(a), std::sin(a)));
      }
      r.lanes_forward = 2;  // a wide one-way ring
      r.lanes_backward = 0;
      town->roads.push_back(std::move(r));
    }
  }
}

// Raises the class rank (3 road, 2 parking, 1 sidewalk) of every raster cell by its distance to
// the segment a -> b: within r_road road, within r_park parking, within r_walk sidewalk.
void stampSegment(const Town& town, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                  double r_road, double r_park, double r_walk, std::vector<std::uint8_t>* rank) {
  const double cell = town.params.ground_cell_m;
  const double reach = r_walk + cell;
  const int c0 = std::max(
      0, static_cast<int>((std::min(a.x(), b.x()) - reach - town.raster_origin.x()) / cell));
  const int c1 =
      std::min(town.raster_w - 1,
               static_cast<int>((std::max(a.x(), b.x()) + reach - town.raster_origin.x()) / cell));
  const int r0 = std::max(
      0, static_cast<int>((std::min(a.y(), b.y()) - reach - town.raster_origin.y()) / cell));
  const int r1 =
      std::min(town.raster_h - 1,
               static_cast<int>((std::max(a.y(), b.y()) + reach - town.raster_origin.y()) / cell));
  for (int rr = r0; rr <= r1; ++rr) {
    for (int cc = c0; cc <= c1; ++cc) {
      const Eigen::Vector2d p = town.raster_origin + Eigen::Vector2d(cc + 0.5, rr + 0.5) * cell;
      const double dd = segDistance(p, a, b);
      const std::size_t k = static_cast<std::size_t>(rr) * town.raster_w + cc;
      std::uint8_t rk = dd <= r_road ? 3 : dd <= r_park ? 2 : dd <= r_walk ? 1 : 0;
      if (rk > (*rank)[k]) (*rank)[k] = rk;
    }
  }
}

// The paved radius of each junction: the widest road's half width + 1.5 m, a turning circle of
// 9 m at a dead end.
std::vector<double> junctionRadii(const Town& town) {
  std::vector<double> junction_radius(town.junctions.size(), 0.0);
  for (const auto& r : town.roads) {
    const double hw = r.halfWidth(town.params.lane_width_m);
    junction_radius[r.from] = std::max(junction_radius[r.from], hw + 1.5);
    junction_radius[r.to] = std::max(junction_radius[r.to], hw + 1.5);
  }
  std::vector<int> road_degree(town.junctions.size(), 0);
  for (const auto& r : town.roads) ++road_degree[r.from], ++road_degree[r.to];
  for (std::size_t k = 0; k < town.junctions.size(); ++k) {
    if (road_degree[k] == 1) junction_radius[k] = 9.0;  // turning circle at a dead end
  }
  return junction_radius;
}

// Ground raster: road, parking, sidewalk, terrain, from the roads' and junctions' stamps.
void rasterizeGround(Town* town) {
  const TownParams& params = town->params;
  const double half = params.size_m / 2;
  const double cell = params.ground_cell_m;
  const double margin = 30.0;
  town->raster_origin = Eigen::Vector2d(-half - margin, -half - margin);
  town->raster_w = town->raster_h =
      static_cast<int>(std::ceil((params.size_m + 2 * margin) / cell));
  const std::size_t ncell = static_cast<std::size_t>(town->raster_w) * town->raster_h;
  town->ground_label.assign(ncell, label::kTerrain);
  town->occupied.assign(ncell, 0);
  std::vector<std::uint8_t> rank(ncell, 0);  // 3 road, 2 parking, 1 sidewalk
  const std::vector<double> junction_radius = junctionRadii(*town);
  for (const auto& r : town->roads) {
    const double hw = r.halfWidth(params.lane_width_m);
    const double park = (r.parking_left || r.parking_right) ? params.parking_width_m : 0.0;
    for (std::size_t i = 0; i + 1 < r.centreline.size(); ++i) {
      stampSegment(*town, r.centreline.points[i], r.centreline.points[i + 1], hw, hw + park,
                   hw + park + params.sidewalk_width_m, &rank);
    }
  }
  for (std::size_t k = 0; k < town->junctions.size(); ++k) {
    stampSegment(*town, town->junctions[k], town->junctions[k], junction_radius[k],
                 junction_radius[k], junction_radius[k] + params.sidewalk_width_m, &rank);
  }
  for (std::size_t k = 0; k < ncell; ++k) {
    switch (rank[k]) {
      case 3:
        town->ground_label[k] = label::kRoad;
        break;
      case 2:
        town->ground_label[k] = label::kParking;
        break;
      case 1:
        town->ground_label[k] = label::kSidewalk;
        break;
      default:
        town->ground_label[k] = label::kTerrain;
    }
  }
}

// Ground mesh vertices: one per cell corner, raised by the curb where any touching cell is not
// drivable.
void addGroundVertices(Town* town) {
  const double cell = town->params.ground_cell_m;
  const int vw = town->raster_w + 1, vh = town->raster_h + 1;
  TownMesh& m = town->mesh;
  m.vertices.reserve(static_cast<std::size_t>(vw) * vh + 200000);
  for (int r = 0; r < vh; ++r) {
    for (int c = 0; c < vw; ++c) {
      const double x = town->raster_origin.x() + c * cell, y = town->raster_origin.y() + r * cell;
      bool raised = false;
      for (int dr = -1; dr <= 0 && !raised; ++dr)
        for (int dc = -1; dc <= 0 && !raised; ++dc) {
          const int rr = r + dr, cc = c + dc;
          if (rr < 0 || cc < 0 || rr >= town->raster_h || cc >= town->raster_w) continue;
          const auto l = town->ground_label[static_cast<std::size_t>(rr) * town->raster_w + cc];
          raised = l == label::kSidewalk || l == label::kTerrain;
        }
      m.vertices.emplace_back(
          static_cast<float>(x), static_cast<float>(y),
          static_cast<float>(town->groundZ(x, y) + (raised ? town->params.curb_height_m : 0.0)));
    }
  }
}

// Ground mesh triangles: two per cell, labelled with the cell's class; grass patches, where
// low-frequency noise of a random phase is below grass_fraction, reflect less than bare terrain.
void addGroundTriangles(TownRandom& random, Town* town) {
  const double cell = town->params.ground_cell_m;
  const int vw = town->raster_w + 1;
  TownMesh& m = town->mesh;
  const double gphase = random.uniform(0, 100);
  for (int r = 0; r < town->raster_h; ++r) {
    for (int c = 0; c < town->raster_w; ++c) {
      const int v00 = r * vw + c;
      m.triangles.emplace_back(v00, v00 + 1, v00 + vw + 1);
      m.triangles.emplace_back(v00, v00 + vw + 1, v00 + vw);
      const auto l = town->ground_label[static_cast<std::size_t>(r) * town->raster_w + c];
      float refl = 0.25f;
      if (l == label::kRoad) refl = 0.36f;
      if (l == label::kParking) refl = 0.38f;
      if (l == label::kSidewalk) refl = 0.42f;
      if (l == label::kTerrain) {
        const double x = c * cell, y = r * cell;
        const double g = 0.5 + 0.5 * std::sin(x / 23.0 + gphase) * std::sin(y / 31.0 - gphase);
        refl = g < town->params.grass_fraction ? 0.3f : 0.45f;
      }
      for (int t = 0; t < 2; ++t) {
        m.labels.push_back(l);
        m.reflectance.push_back(refl);
      }
    }
  }
}

// The raster cell holding p, -1 outside the raster.
long rasterCell(const Town& town, const Eigen::Vector2d& p) {
  const double cell = town.params.ground_cell_m;
  const int c = static_cast<int>(std::floor((p.x() - town.raster_origin.x()) / cell));
  const int r = static_cast<int>(std::floor((p.y() - town.raster_origin.y()) / cell));
  if (c < 0 || r < 0 || c >= town.raster_w || r >= town.raster_h) return -1;
  return static_cast<long>(r) * town.raster_w + c;
}

// Whether every sample of the rectangle (half length hl along yaw, half depth hd) is free
// terrain inside the raster.
bool footprintFree(const Town& town, const Eigen::Vector2d& centre, double hl, double hd,
                   double yaw) {
  const double cell = town.params.ground_cell_m;
  const Eigen::Vector2d ax(std::cos(yaw), std::sin(yaw)), ay(-ax.y(), ax.x());
  for (double a = -hl; a <= hl + 1e-9; a += cell * 0.9) {
    for (double b = -hd; b <= hd + 1e-9; b += cell * 0.9) {
      const long k = rasterCell(town, centre + ax * a + ay * b);
      if (k < 0) return false;
      if (town.ground_label[k] != label::kTerrain || town.occupied[k]) return false;
    }
  }
  return true;
}

// Marks the samples of a free footprint (footprintFree) occupied.
void markFootprint(const Eigen::Vector2d& centre, double hl, double hd, double yaw, Town* town) {
  const double cell = town->params.ground_cell_m;
  const Eigen::Vector2d ax(std::cos(yaw), std::sin(yaw)), ay(-ax.y(), ax.x());
  for (double a = -hl; a <= hl + 1e-9; a += cell * 0.9) {
    for (double b = -hd; b <= hd + 1e-9; b += cell * 0.9) {
      const long k = rasterCell(*town, centre + ax * a + ay * b);
      if (k < 0) return;
      town->occupied[k] = 1;
    }
  }
}

// A centreline sample seen from one side of its road: the sample, the road's direction and left
// normal, and the offsets out to that side's zones.
struct Roadside {
  Eigen::Vector2d base, t, nl;
  double yaw;
  int side;         // +1 left, -1 right
  double hw;        // half width of the carriageway
  double park;      // parking width (on both sides when the road has parking on either)
  double walk_out;  // outer edge of the sidewalk
};

// Where the next object of each kind may stand on one side, as arc length along the road.
struct NextObjects {
  double building, tree, pole, car;
};

// A parked car (body and cabin) on the parking lane, when the side has parking and the draw says
// so.
void parkCar(const Roadside& at, bool parking, double s, TownRandom& random, Town* town,
             NextObjects* next) {
  const TownParams& params = town->params;
  if (s >= next->car && parking && random.unit() < params.parked_car_probability) {
    const Eigen::Vector2d cpos = at.base + at.nl * at.side * (at.hw + 0.5 * params.parking_width_m);
    if (town->groundLabelAt(cpos.x(), cpos.y()) == label::kParking) {
      const float zc = static_cast<float>(town->groundZ(cpos.x(), cpos.y()));
      town->mesh.addBox({float(cpos.x()), float(cpos.y()), zc + 0.55f}, {2.2f, 0.9f, 0.4f},
                        float(at.yaw), label::kCar, 0.5f);
      town->mesh.addBox({float(cpos.x()), float(cpos.y()), zc + 1.2f}, {1.2f, 0.8f, 0.3f},
                        float(at.yaw), label::kCar, 0.2f);
    }
    next->car = s + random.uniform(5.5, 9.0);
  } else if (s >= next->car) {
    next->car = s + random.uniform(5.5, 9.0);
  }
}

// A tree (trunk and crown) near the sidewalk's outer edge.
void plantTree(const Roadside& at, double s, TownRandom& random, Town* town, NextObjects* next) {
  const TownParams& params = town->params;
  if (!(params.tree_spacing_m > 0 && s >= next->tree)) return;
  const Eigen::Vector2d tp = at.base + at.nl * at.side * (at.walk_out - 0.6);
  if (town->groundLabelAt(tp.x(), tp.y()) == label::kSidewalk) {
    const float zt = static_cast<float>(town->groundZ(tp.x(), tp.y()) + params.curb_height_m);
    const float h = static_cast<float>(random.uniform(3.0, 5.0));
    town->mesh.addBox({float(tp.x()), float(tp.y()), zt + h / 2}, {0.18f, 0.18f, h / 2}, 0.f,
                      label::kTrunk, 0.35f);
    const float cr = static_cast<float>(random.uniform(1.5, 2.8));
    town->mesh.addBox({float(tp.x()), float(tp.y()), zt + h + cr * 0.8f}, {cr, cr, cr * 0.9f},
                      float(random.uniform(0, 1.5)), label::kVegetation, 0.55f, true);
  }
  next->tree = s + params.tree_spacing_m * random.uniform(0.7, 1.3);
}

// A pole near the sidewalk's inner edge.
void placePole(const Roadside& at, double s, TownRandom& random, Town* town, NextObjects* next) {
  const TownParams& params = town->params;
  if (!(params.pole_spacing_m > 0 && s >= next->pole)) return;
  const Eigen::Vector2d pp = at.base + at.nl * at.side * (at.hw + at.park + 0.4);
  if (town->groundLabelAt(pp.x(), pp.y()) == label::kSidewalk) {
    const float zp = static_cast<float>(town->groundZ(pp.x(), pp.y()) + params.curb_height_m);
    town->mesh.addBox({float(pp.x()), float(pp.y()), zp + 3.5f}, {0.1f, 0.1f, 3.5f}, 0.f,
                      label::kPole, 0.6f);
  }
  next->pole = s + params.pole_spacing_m * random.uniform(0.8, 1.2);
}

// A building set back behind the sidewalk where its footprint is free terrain, with a fence
// along the front yard at random; else the next try 2 m on.
void placeBuilding(const Roadside& at, double s, TownRandom& random, Town* town,
                   NextObjects* next) {
  const TownParams& params = town->params;
  if (s < next->building) return;
  const bool suburban = params.style == "suburban";
  const double frontage = suburban ? random.uniform(10, 16) : random.uniform(12, 30);
  const double depth = params.building_depth_m * random.uniform(0.8, 1.2);
  const double setback = random.uniform(params.setback_min_m, params.setback_max_m);
  const Eigen::Vector2d centre =
      at.base + at.t * (frontage / 2) + at.nl * at.side * (at.walk_out + setback + depth / 2 + 0.3);
  if (!footprintFree(*town, centre, frontage / 2, depth / 2, at.yaw)) {
    next->building = s + 2.0;
    return;
  }
  markFootprint(centre, frontage / 2, depth / 2, at.yaw, town);
  const double height = random.uniform(params.building_height_min_m, params.building_height_max_m);
  const double z0 = town->groundZ(at.base.x(), at.base.y());
  const float zb = static_cast<float>(z0 + params.curb_height_m);
  town->mesh.addBox({float(centre.x()), float(centre.y()), zb + float(height / 2) - 0.5f},
                    {float(frontage / 2), float(depth / 2), float(height / 2) + 0.5f},
                    float(at.yaw), label::kBuilding, static_cast<float>(random.uniform(0.25, 0.6)));
  // Fence or wall along the front yard of suburban houses.
  if (setback > 2.0 && random.unit() < params.fence_probability) {
    const Eigen::Vector2d fc =
        at.base + at.t * (frontage / 2) + at.nl * at.side * (at.walk_out + 0.4);
    town->mesh.addBox({float(fc.x()), float(fc.y()), zb + 0.6f}, {float(frontage / 2), 0.05f, 0.6f},
                      float(at.yaw), label::kFence, 0.4f);
  }
  next->building = s + frontage +
                   (random.unit() < params.building_gap_probability ? random.uniform(5, 12)
                                                                    : random.uniform(0.2, 1.0));
}

// Walks one side of a road (+1 left, -1 right) from its start and places parked cars, trees,
// poles and buildings along it.
void furnishRoadSide(const TownRoad& r, int side, TownRandom& random, Town* town) {
  const TownParams& params = town->params;
  const auto& pts = r.centreline.points;
  const bool parking = side > 0 ? r.parking_left : r.parking_right;
  Roadside at;
  at.side = side;
  at.hw = r.halfWidth(params.lane_width_m);
  at.park = (r.parking_left || r.parking_right) ? params.parking_width_m : 0.0;
  at.walk_out = at.hw + at.park + params.sidewalk_width_m;
  NextObjects next;
  next.building = random.uniform(0, 6);
  next.tree = random.uniform(0, params.tree_spacing_m);
  next.pole = random.uniform(0, params.pole_spacing_m);
  next.car = random.uniform(0, 4);
  double s = 0.0;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const Eigen::Vector2d d = (pts[i + 1] - pts[i]);
    const double len = d.norm();
    if (len < 1e-6) continue;
    at.t = d / len;
    at.nl = Eigen::Vector2d(-at.t.y(), at.t.x());
    at.yaw = std::atan2(at.t.y(), at.t.x());
    at.base = pts[i];
    parkCar(at, parking, s, random, town, &next);
    plantTree(at, s, random, town, &next);
    placePole(at, s, random, town, &next);
    placeBuilding(at, s, random, town, &next);
    s += len;
  }
}

}  // namespace

core::Expected<Town> buildTown(const TownParams& params, std::uint64_t seed) {
  ORFIELD_RETURN_IF_ERROR(params.validate());
  TownRandom random(seed);
  Town town;
  town.params = params;
  // The road graph: a jittered grid of junctions, edges dropped at random but connected, one dead
  // end, roundabouts.
  const JunctionGrid grid = placeJunctions(params, random, &town);
  std::vector<Edge> edges = drawGridEdges(grid, params, random);
  reconnectDroppedEdges(town.junctions.size(), &edges);
  const std::vector<int> degree = keptDegrees(edges, town.junctions.size());
  const std::size_t dead_end = addDeadEnd(grid, &town, &edges);
  const std::vector<Ring> rings = placeRoundabouts(grid, degree, params, random, &town, &edges);
  // Roads with lanes, curves and parking, then the ring arcs.
  for (const Edge& e : edges) {
    if (e.keep) town.roads.push_back(gridRoad(e, grid, dead_end, params, town, random));
  }
  addRingRoads(rings, params, &town);
  // The ground and its mesh, then the objects along each road side.
  rasterizeGround(&town);
  addGroundVertices(&town);
  addGroundTriangles(random, &town);
  for (const auto& r : town.roads) {
    for (int side = -1; side <= 1; side += 2) furnishRoadSide(r, side, random, &town);
  }
  return town;
}

}  // namespace orfield::sim
