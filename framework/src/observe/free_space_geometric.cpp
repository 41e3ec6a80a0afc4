// Geometric free space without labels or training, per BEV cell: the lowest and highest point of
// each cell, a ground plane fitted robustly to the lowest points (seeded at the sensor's ground,
// lower-envelope band), the height-above-ground, height-step and slope tests, then the label
// pipeline's padding and cleaning on the resulting pseudo-classes (ground, raised, obstacle).
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "orfield/observe/free_space.hpp"

namespace orfield::observe {

core::Status GeometricFreeSpaceParams::validate() const {
  auto bad = [](const char* name, double v, const char* range) {
    return core::invalidArgument(std::string("free_space.") + name + " = " + std::to_string(v) +
                                 " must be " + range);
  };
  if (!(plane_distance_m > 0.0 && plane_distance_m < 2.0)) {
    return bad("plane_distance_m", plane_distance_m, "in (0, 2) m");
  }
  if (plane_iterations < 1 || plane_iterations > 10000) {
    return bad("plane_iterations", plane_iterations, "within [1, 10000]");
  }
  if (!(plane_radius_m > 1.0)) return bad("plane_radius_m", plane_radius_m, "> 1 m");
  if (plane_max_points < 10) return bad("plane_max_points", plane_max_points, ">= 10");
  if (!(obstacle_height_m > 0.0 && obstacle_height_m < clearance_m)) {
    return bad("obstacle_height_m", obstacle_height_m, "in (0, clearance_m) m");
  }
  if (!(max_step_m > 0.0)) return bad("max_step_m", max_step_m, "> 0 m");
  if (!(max_slope_deg > 0.0 && max_slope_deg < 90.0)) {
    return bad("max_slope_deg", max_slope_deg, "in (0, 90) deg");
  }
  if (close_radius_cells < 0 || close_radius_cells > 50) {
    return bad("close_radius_cells", close_radius_cells, "within [0, 50]");
  }
  if (ego_pad_radius_cells < 0) return bad("ego_pad_radius_cells", ego_pad_radius_cells, ">= 0");
  if (fill_radius_cells < 0 || fill_radius_cells > 100) {
    return bad("fill_radius_cells", fill_radius_cells, "within [0, 100]");
  }
  return core::Status::ok();
}

namespace {

constexpr int kMinRegionCells = 40;  // as LabelFreeSpaceParams::min_region_cells
constexpr float kNone = std::numeric_limits<float>::infinity();

// Ground plane h = a x + b y + c in the lifted sensor frame (h = z + sensor height).
struct Plane {
  double a = 0.0, b = 0.0, c = 0.0;
};

// Least squares on the lowest point of the cells within the radius whose height above the
// current plane lies in [-2 band, band]. It starts level at a low quantile of the lowest points
// within plane_radius / 4 (the road the vehicle stands on is the lowest large surface around it);
// over the iterations the band tightens from 1.5 to 1 plane_distance and the radius grows from a
// quarter to all of plane_radius, so the fit follows that road and not the raised sidewalks beside
// it. Keeps the previous plane when too few cells qualify or the fit tilts more than 15 deg.
Plane fitGround(const std::vector<float>& lo, const core::GridGeometry& g,
                const GeometricFreeSpaceParams& p) {
  Plane plane;
  const int iterations = std::clamp(p.plane_iterations, 1, 8);  // more change nothing
  const double res = g.resolution_m;
  const core::CellIndex ego = g.egoCell();
  {
    const int rc = static_cast<int>(0.25 * p.plane_radius_m / res);
    std::vector<float> near;
    near.reserve(4096);
    for (int r = std::max(0, ego.row - rc); r <= std::min(g.rows - 1, ego.row + rc); r += 2) {
      for (int c = std::max(0, ego.col - rc); c <= std::min(g.cols - 1, ego.col + rc); c += 2) {
        const float h = lo[static_cast<std::size_t>(r) * g.cols + c];
        if (h != kNone && std::abs(h) < 1.f) near.push_back(h);
      }
    }
    if (near.size() >= 50) {
      auto q = near.begin() + static_cast<std::ptrdiff_t>(near.size() / 4);
      std::nth_element(near.begin(), q, near.end());
      plane.c = *q;
    }
  }
  for (int it = 0; it < iterations; ++it) {
    const double f = iterations == 1 ? 1.0 : static_cast<double>(it) / (iterations - 1);
    const double radius = p.plane_radius_m * (0.25 + 0.75 * f);
    const double band = p.plane_distance_m * (1.5 - 0.5 * f);
    // Rows and columns within the radius; a stride keeps at most ~plane_max_points cells.
    const int rad_cells = static_cast<int>(radius / res);
    const double area = M_PI * rad_cells * rad_cells;
    const int stride = std::max(1, static_cast<int>(std::sqrt(area / p.plane_max_points)));
    double s[3][3] = {}, t[3] = {};
    std::size_t used = 0;
    for (int r = std::max(0, ego.row - rad_cells); r <= std::min(g.rows - 1, ego.row + rad_cells);
         r += stride) {
      const double x = g.front_m - (r + 0.5) * res;
      for (int c = std::max(0, ego.col - rad_cells); c <= std::min(g.cols - 1, ego.col + rad_cells);
           c += stride) {
        const float h = lo[static_cast<std::size_t>(r) * g.cols + c];
        if (h == kNone) continue;
        const double y = g.left_m - (c + 0.5) * res;
        if (x * x + y * y > radius * radius) continue;
        const double e = h - (plane.a * x + plane.b * y + plane.c);
        if (e < -2.0 * band || e > band) continue;
        const double v[3] = {x, y, 1.0};
        for (int i = 0; i < 3; ++i) {
          for (int j = 0; j < 3; ++j) s[i][j] += v[i] * v[j];
          t[i] += v[i] * h;
        }
        ++used;
      }
    }
    if (used < 50) break;
    // Cramer's rule on the 3 x 3 normal equations.
    auto det3 = [](const double m[3][3]) {
      return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
             m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
             m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    };
    const double d = det3(s);
    if (!(std::abs(d) > 1e-9)) break;
    double sol[3];
    for (int k = 0; k < 3; ++k) {
      double m[3][3];
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) m[i][j] = j == k ? t[i] : s[i][j];
      }
      sol[k] = det3(m) / d;
    }
    if (std::hypot(sol[0], sol[1]) > std::tan(15.0 * M_PI / 180.0)) break;
    plane = {sol[0], sol[1], sol[2]};
  }
  return plane;
}

// Cell classes; 0 = unobserved. Only kGround is drivable.
enum : std::uint8_t { kUnobserved = 0, kGround = 1, kRaised = 2, kObstacle = 3 };

// Scratch buffers reused between calls of a thread (no page faults per frame).
struct Workspace {
  std::vector<float> lo, hi, tmp;
  std::vector<std::uint8_t> cls, aux;
  std::vector<std::uint16_t> dist;
  std::vector<std::int32_t> removed;
  std::vector<std::array<int, 2>> disc;  // offsets within disc_radius, nearest first
  int disc_radius = -1;
  // Runs of equal class along the rows: start column, end column (exclusive), row, class, and a
  // union-find parent; run_of_row[r] = index of the first run of row r (size rows + 1).
  struct Run {
    std::int32_t c0, c1, row, parent;
    std::uint8_t cls;
  };
  std::vector<Run> runs;
  std::vector<std::int32_t> run_of_row, size;
};

// Every unobserved cell within `radius` cells of an observed one takes the class of the nearest
// observed cell, as the label padding's fill from the nearest label. Distances are the 3-4
// chamfer metric (two raster passes; within 6 % of the Euclidean distance). Each cell holds
// 4 * distance + class in 16 bits, so one offer is one addition and one minimum (equal
// distances go to the lower class, ground first, as the label fill's scan order mostly does).
void fillFromNearest(std::uint8_t* cls, int rows, int cols, int radius, Workspace* w) {
  if (radius <= 0) return;
  const std::size_t n = static_cast<std::size_t>(rows) * cols;
  constexpr std::uint16_t kFar = 4 * 16000;  // + 4 * 4 still fits std::uint16_t
  constexpr std::uint16_t kAxis = 4 * 3, kDiagonal = 4 * 4;
  std::vector<std::uint16_t>& d = w->dist;
  d.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    d[k] = cls[k] == kUnobserved ? kFar : static_cast<std::uint16_t>(cls[k]);
  }
  auto offer = [](std::uint16_t& to, std::uint16_t from, std::uint16_t step) {
    to = std::min(to, static_cast<std::uint16_t>(from + step));
  };
  // Forward pass: the three cells above and the one to the left; backward: below and right.
  // Offers to row `dr` from the adjacent row `nb`, already final (above in the forward pass,
  // below in the backward pass): straight across and the two diagonals.
  auto fromRow = [&](std::uint16_t* dr, const std::uint16_t* nb) {
    offer(dr[0], nb[0], kAxis);
    if (cols < 2) return;
    offer(dr[0], nb[1], kDiagonal);
    for (int c = 1; c + 1 < cols; ++c) {
      std::uint16_t x = dr[c];
      offer(x, nb[c], kAxis);
      offer(x, nb[c - 1], kDiagonal);
      offer(x, nb[c + 1], kDiagonal);
      dr[c] = x;
    }
    offer(dr[cols - 1], nb[cols - 1], kAxis);
    offer(dr[cols - 1], nb[cols - 2], kDiagonal);
  };
  for (int r = 0; r < rows; ++r) {
    std::uint16_t* dr = &d[static_cast<std::size_t>(r) * cols];
    if (r > 0) fromRow(dr, dr - cols);
    for (int c = 1; c < cols; ++c) offer(dr[c], dr[c - 1], kAxis);
  }
  for (int r = rows - 1; r >= 0; --r) {
    std::uint16_t* dr = &d[static_cast<std::size_t>(r) * cols];
    if (r + 1 < rows) fromRow(dr, dr + cols);
    for (int c = cols - 2; c >= 0; --c) offer(dr[c], dr[c + 1], kAxis);
  }
  // Cells beyond the radius stay unobserved.
  const int reach = 3 * radius;
  for (std::size_t k = 0; k < n; ++k) {
    if (cls[k] == kUnobserved && (d[k] >> 2) <= reach) {
      cls[k] = static_cast<std::uint8_t>(d[k] & 3);
    }
  }
}

// Runs of equal, observed class per row, joined by union-find with the 4-connected runs of the
// row above: the connected components of the class image. Returns the root of every run in
// w->runs[i].parent and the cell count per root in w->size.
void labelRuns(const std::uint8_t* cls, int rows, int cols, Workspace* w) {
  auto& runs = w->runs;
  runs.clear();
  w->run_of_row.assign(static_cast<std::size_t>(rows) + 1, 0);
  for (int r = 0; r < rows; ++r) {
    w->run_of_row[static_cast<std::size_t>(r)] = static_cast<std::int32_t>(runs.size());
    const std::uint8_t* row = cls + static_cast<std::size_t>(r) * cols;
    for (int c = 0; c < cols;) {
      const std::uint8_t v = row[c];
      int e = c + 1;
      while (e < cols && row[e] == v) ++e;
      if (v != kUnobserved) {
        runs.push_back({c, e, r, static_cast<std::int32_t>(runs.size()), v});
      }
      c = e;
    }
  }
  w->run_of_row[static_cast<std::size_t>(rows)] = static_cast<std::int32_t>(runs.size());
  auto find = [&runs](std::int32_t i) {
    while (runs[i].parent != i) {
      runs[i].parent = runs[runs[i].parent].parent;
      i = runs[i].parent;
    }
    return i;
  };
  for (int r = 1; r < rows; ++r) {
    std::int32_t a = w->run_of_row[r - 1];
    const std::int32_t a_end = w->run_of_row[r];
    const std::int32_t b_end = w->run_of_row[r + 1];
    for (std::int32_t b = a_end; b < b_end; ++b) {
      // Runs of the row above overlapping [c0, c1) in columns.
      while (a < a_end && runs[a].c1 <= runs[b].c0) ++a;
      for (std::int32_t q = a; q < a_end && runs[q].c0 < runs[b].c1; ++q) {
        if (runs[q].cls != runs[b].cls) continue;
        const std::int32_t x = find(q), y = find(b);
        if (x != y) runs[std::max(x, y)].parent = std::min(x, y);
      }
    }
  }
  w->size.assign(runs.size(), 0);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const std::int32_t root = find(static_cast<std::int32_t>(i));
    runs[i].parent = root;
    w->size[static_cast<std::size_t>(root)] += runs[i].c1 - runs[i].c0;
  }
}

// 4-connected same-class regions of fewer than min_cells cells become unobserved; their cells
// are appended to *removed.
void removeSmallRegions(std::uint8_t* cls, int rows, int cols, int min_cells,
                        std::vector<std::int32_t>* removed, Workspace* w) {
  labelRuns(cls, rows, cols, w);
  for (const auto& run : w->runs) {
    if (w->size[static_cast<std::size_t>(run.parent)] >= min_cells) continue;
    for (int c = run.c0; c < run.c1; ++c) {
      const std::int32_t k = run.row * cols + c;
      cls[k] = kUnobserved;
      removed->push_back(k);
    }
  }
}

// The second fill of the label padding, which only reaches the removed cells (every other cell
// within the radius of an observed one was filled before): each takes the class of the nearest
// observed cell within `radius`, searched over the disc's offsets in order of distance.
void refillRemoved(std::uint8_t* cls, int rows, int cols, int radius,
                   const std::vector<std::int32_t>& removed, Workspace* w) {
  if (radius <= 0 || removed.empty()) return;
  if (w->disc_radius != radius) {
    w->disc.clear();
    for (int dr = -radius; dr <= radius; ++dr) {
      for (int dc = -radius; dc <= radius; ++dc) {
        if (dr * dr + dc * dc <= radius * radius) w->disc.push_back({dr, dc});
      }
    }
    std::stable_sort(w->disc.begin(), w->disc.end(), [](const auto& x, const auto& y) {
      return x[0] * x[0] + x[1] * x[1] < y[0] * y[0] + y[1] * y[1];
    });
    w->disc_radius = radius;
  }
  std::vector<std::uint8_t>& to = w->aux;
  to.assign(removed.size(), kUnobserved);
  for (std::size_t i = 0; i < removed.size(); ++i) {
    const int r = removed[i] / cols, c = removed[i] % cols;
    for (const auto& d : w->disc) {
      const int nr = r + d[0], nc = c + d[1];
      if (nr < 0 || nc < 0 || nr >= rows || nc >= cols) continue;
      const std::uint8_t v = cls[nr * cols + nc];
      if (v != kUnobserved) {
        to[i] = v;
        break;
      }
    }
  }
  for (std::size_t i = 0; i < removed.size(); ++i) cls[removed[i]] = to[i];
}

// The 4-connected ground region holding `seed`, or the one of the ground cell nearest to it.
Mask groundRegionNear(const std::uint8_t* cls, const core::GridGeometry& g, core::CellIndex seed,
                      Workspace* w) {
  Mask out(g, 0);
  const int rows = g.rows, cols = g.cols;
  std::int32_t start = -1;
  if (g.contains(seed) && cls[g.linearIndex(seed)] == kGround) {
    start = static_cast<std::int32_t>(g.linearIndex(seed));
  } else {
    // Nearest ground cell by growing square rings (Euclidean within the first ring that hits).
    const int max_ring = std::max(rows, cols);
    for (int ring = 1; ring <= max_ring && start < 0; ++ring) {
      long best = -1;
      for (int r = seed.row - ring; r <= seed.row + ring; ++r) {
        if (r < 0 || r >= rows) continue;
        const bool edge = r == seed.row - ring || r == seed.row + ring;
        for (int c = seed.col - ring; c <= seed.col + ring; c += edge ? 1 : 2 * ring) {
          if (c < 0 || c >= cols || cls[r * cols + c] != kGround) continue;
          const long d = static_cast<long>(r - seed.row) * (r - seed.row) +
                         static_cast<long>(c - seed.col) * (c - seed.col);
          if (best < 0 || d < best) best = d, start = r * cols + c;
        }
      }
    }
    if (start < 0) return out;
  }
  labelRuns(cls, rows, cols, w);
  // The run holding the start cell, then every run with its root.
  const int sr = start / cols, sc = start % cols;
  std::int32_t root = -1;
  for (std::int32_t i = w->run_of_row[sr]; i < w->run_of_row[sr + 1]; ++i) {
    if (w->runs[i].c0 <= sc && sc < w->runs[i].c1) root = w->runs[i].parent;
  }
  std::uint8_t* o = out.data();
  for (const auto& run : w->runs) {
    if (run.parent != root) continue;
    std::fill(o + static_cast<std::ptrdiff_t>(run.row) * cols + run.c0,
              o + static_cast<std::ptrdiff_t>(run.row) * cols + run.c1, std::uint8_t{1});
  }
  return out;
}

// One pass over the points: per cell the lowest point (w->lo) and the highest one below the
// clearance (w->hi), as heights h = z + sensor height; the clearance is taken above the nominal
// ground h = 0. Cells without points hold kNone (and -kNone).
void cellHeightRange(const core::PointCloud& cloud, const BevParams& bev,
                     const GeometricFreeSpaceParams& p, Workspace* w) {
  const core::GridGeometry& g = bev.geometry;
  const int rows = g.rows, cols = g.cols;
  const std::size_t n = g.cellCount();
  const float lift = static_cast<float>(bev.sensor_height_m);
  std::vector<float>& lo = w->lo;
  std::vector<float>& hi = w->hi;
  lo.assign(n, kNone);
  hi.assign(n, -kNone);
  const float inv_res = static_cast<float>(1.0 / g.resolution_m);
  const float front = static_cast<float>(g.front_m), left = static_cast<float>(g.left_m);
  const float frows = static_cast<float>(rows), fcols = static_cast<float>(cols);
  const float h_min = static_cast<float>(bev.z_min_m);
  const float h_max = static_cast<float>(bev.z_max_m);
  const float clearance = static_cast<float>(p.clearance_m);
  for (const auto& q : cloud.points) {
    const float rr = (front - q.x) * inv_res, cc = (left - q.y) * inv_res;
    const float h = q.z + lift;
    // NaN fails every comparison and drops out here.
    if (!(rr >= 0.f && cc >= 0.f && rr < frows && cc < fcols && h >= h_min && h <= h_max)) continue;
    const std::size_t k = static_cast<std::size_t>(rr) * cols + static_cast<std::size_t>(cc);
    lo[k] = std::min(lo[k], h);
    if (h <= clearance) hi[k] = std::max(hi[k], h);
  }
}

// Heights above the ground plane (w->lo and w->hi in place), then the per-cell classes (w->cls):
// obstacle (a point higher than obstacle_height), raised (the lowest point more than max_step
// above the ground or 2 max_step below it, or a step inside the cell), ground.
void classifyCells(const Plane& plane, const core::GridGeometry& g,
                   const GeometricFreeSpaceParams& p, Workspace* w) {
  const int rows = g.rows, cols = g.cols;
  std::vector<float>& lo = w->lo;
  std::vector<float>& hi = w->hi;
  std::vector<std::uint8_t>& cls = w->cls;
  cls.assign(g.cellCount(), kUnobserved);
  const float step = static_cast<float>(p.max_step_m);
  const float obstacle = static_cast<float>(p.obstacle_height_m);
  for (int r = 0; r < rows; ++r) {
    const double x = g.front_m - (r + 0.5) * g.resolution_m;
    const float row_ground = static_cast<float>(plane.a * x + plane.c);
    const float dy = static_cast<float>(plane.b * g.resolution_m);
    float ground = row_ground + static_cast<float>(plane.b * (g.left_m - 0.5 * g.resolution_m));
    for (int c = 0; c < cols; ++c, ground -= dy) {
      const std::size_t k = static_cast<std::size_t>(r) * cols + c;
      if (lo[k] == kNone) continue;
      lo[k] -= ground;
      hi[k] -= ground;
      if (hi[k] >= obstacle) {
        cls[k] = kObstacle;
      } else if (hi[k] == -kNone) {
        cls[k] = kRaised;  // only overhanging points (canopy, signs): the ground is not seen
      } else if (lo[k] > step || lo[k] < -2.f * step || hi[k] - lo[k] > step) {
        cls[k] = kRaised;
      } else {
        cls[k] = kGround;
      }
    }
  }
}

// Height-step and slope tests between ground cells: the higher side of a step larger than
// max_step to an observed 8-neighbour, and cells where the lowest points rise faster than
// max_slope over +-2 cells (rows or columns), are raised.
void raiseStepsAndSlopes(const core::GridGeometry& g, const GeometricFreeSpaceParams& p,
                         Workspace* w) {
  const int rows = g.rows, cols = g.cols;
  const std::vector<float>& lo = w->lo;
  std::vector<std::uint8_t>& cls = w->cls;
  const float step = static_cast<float>(p.max_step_m);
  const float max_rise =
      static_cast<float>(4.0 * g.resolution_m * std::tan(p.max_slope_deg * M_PI / 180.0));
  // Minimum of the lowest points over 3 columns, then over 3 rows (unobserved = +inf).
  std::vector<float>& m3 = w->tmp;
  m3.resize(g.cellCount());
  for (int r = 0; r < rows && cols >= 2; ++r) {
    const float* l = &lo[static_cast<std::size_t>(r) * cols];
    float* m = &m3[static_cast<std::size_t>(r) * cols];
    m[0] = std::min(l[0], l[1]);
    for (int c = 1; c + 1 < cols; ++c) m[c] = std::min(std::min(l[c - 1], l[c]), l[c + 1]);
    m[cols - 1] = std::min(l[cols - 2], l[cols - 1]);
  }
  for (int r = 2; r + 2 < rows; ++r) {
    const std::size_t k0 = static_cast<std::size_t>(r) * cols;
    const float* l = &lo[k0];
    const float* up2 = l - 2 * cols;
    const float* dn2 = l + 2 * cols;
    const float* mu = &m3[k0 - cols];
    const float* mm = &m3[k0];
    const float* md = &m3[k0 + cols];
    std::uint8_t* cr = &cls[k0];
    for (int c = 2; c + 2 < cols; ++c) {
      const float lowest = std::min(std::min(mu[c], mm[c]), md[c]);
      const bool step_up = l[c] - step > lowest;
      const bool rows_seen = up2[c] != kNone && dn2[c] != kNone;
      const bool cols_seen = l[c - 2] != kNone && l[c + 2] != kNone;
      const bool steep = (rows_seen && std::abs(dn2[c] - up2[c]) > max_rise) ||
                         (cols_seen && std::abs(l[c + 2] - l[c - 2]) > max_rise);
      cr[c] = (cr[c] == kGround && (step_up || steep)) ? std::uint8_t{kRaised} : cr[c];
    }
  }
}

// Unobserved cells within `radius` cells of the ego are ground: the blind circle under the sensor.
void padEgoCircle(const core::GridGeometry& g, int radius, std::uint8_t* cls) {
  const int rows = g.rows, cols = g.cols;
  const core::CellIndex ego = g.egoCell();
  const int pr = radius;
  for (int r = std::max(0, ego.row - pr); r <= std::min(rows - 1, ego.row + pr); ++r) {
    for (int c = std::max(0, ego.col - pr); c <= std::min(cols - 1, ego.col + pr); ++c) {
      const std::size_t k = static_cast<std::size_t>(r) * cols + c;
      if ((r - ego.row) * (r - ego.row) + (c - ego.col) * (c - ego.col) <= pr * pr &&
          cls[k] == kUnobserved) {
        cls[k] = kGround;
      }
    }
  }
}

}  // namespace

core::Expected<Mask> geometricFreeSpace(const core::PointCloud& cloud, const BevParams& bev,
                                        const GeometricFreeSpaceParams& p) {
  ORFIELD_RETURN_IF_ERROR(bev.validate());
  ORFIELD_RETURN_IF_ERROR(p.validate());
  const core::GridGeometry& g = bev.geometry;
  const int rows = g.rows, cols = g.cols;
  thread_local Workspace w;

  cellHeightRange(cloud, bev, p, &w);
  const Plane plane = fitGround(w.lo, g, p);
  classifyCells(plane, g, p, &w);
  raiseStepsAndSlopes(g, p, &w);

  // The label padding on these classes: unobserved cells near the ego are ground (the blind
  // circle under the sensor), unobserved cells take the nearest observed class within
  // fill_radius, small regions are dropped and filled again, the ground region of the ego.
  std::vector<std::uint8_t>& cls = w.cls;
  padEgoCircle(g, p.ego_pad_radius_cells, cls.data());
  // The label padding fills twice (before and after the cleaning), the second time from the
  // cells filled the first time: its reach is twice the radius. One fill of twice the radius,
  // the cleaning, then the refill of the cleaned cells does the same in one distance pass.
  const int reach = 2 * p.fill_radius_cells;
  fillFromNearest(cls.data(), rows, cols, reach, &w);
  w.removed.clear();
  removeSmallRegions(cls.data(), rows, cols, kMinRegionCells, &w.removed, &w);
  refillRemoved(cls.data(), rows, cols, reach, w.removed, &w);
  if (!p.connected_to_ego) {
    Mask free(g, 0);
    for (std::size_t k = 0; k < g.cellCount(); ++k) free.data()[k] = cls[k] == kGround;
    return free;
  }
  return groundRegionNear(cls.data(), g, g.egoCell(), &w);
}

}  // namespace orfield::observe
