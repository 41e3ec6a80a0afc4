// The authors' RRT* (method-reference §5.2): a plain node list scanned linearly (the rules for
// ties and the same-cell bonus are theirs, so no spatial index), positions in the continuous cell
// coordinates (row, col) of the search grid, edges rasterised cell by cell.
#include "orfield/plan/authors_rrt.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <random>
#include <vector>

#include "orfield/plan/field_filters.hpp"
#include "orfield/plan/glibc_rand.hpp"
#include "plan_common.hpp"

namespace orfield::plan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
using Rc = Eigen::Vector2d;  // continuous cell coordinates (row, col) of the search grid

// Integer Bresenham from cell a to cell b, both included; visit returns false to stop.
template <class Visit>
void bresenhamCells(core::CellIndex a, core::CellIndex b, Visit&& visit) {
  const int dr = std::abs(b.row - a.row), dc = std::abs(b.col - a.col);
  const int sr = a.row < b.row ? 1 : -1, sc = a.col < b.col ? 1 : -1;
  int err = dc - dr;
  core::CellIndex c = a;
  while (true) {
    if (!visit(c)) return;
    if (c == b) return;
    const int e2 = 2 * err;
    if (e2 > -dr) {
      err -= dr;
      c.col += sc;
    }
    if (e2 < dc) {
      err += dc;
      c.row += sr;
    }
  }
}

core::CellIndex cellOfRc(const Rc& p) {
  return {static_cast<int>(std::floor(p.x())), static_cast<int>(std::floor(p.y()))};
}

// The grid the tree grows in: the request's field and free space, or their 2 x 2 block means.
struct SearchGrid {
  SearchGrid() = default;
  SearchGrid(const SearchGrid&) = delete;  // `field` and `free` may point into it
  SearchGrid& operator=(const SearchGrid&) = delete;

  core::GridGeometry geometry;
  const core::OrField* field = nullptr;            // null without a field
  const core::Grid<std::uint8_t>* free = nullptr;  // drivable cells (kFreeSpace only)
  std::optional<core::OrField> coarse_field;       // what `field` points at when downsampled
  std::optional<core::Grid<std::uint8_t>> coarse_free;
  std::string note;
};

// Fills `grid` in place (its pointers may point into it).
void prepareGrid(const plugin::PlanRequest& request, const AuthorsRrtParams& params,
                 SearchGrid* grid) {
  grid->field = request.field;
  if (params.area == AuthorsRrtParams::Area::kFreeSpace) {
    const core::Observation* obs = request.observation;
    if (obs != nullptr && obs->free_space &&
        (request.field == nullptr || obs->free_space->geometry() == request.field->geometry())) {
      grid->free = &*obs->free_space;
    } else {
      grid->note = "no free space matching the grid: searched everywhere; ";
    }
  }
  grid->geometry = request.field ? request.field->geometry() : request.observation->geometry;
  if (!params.downsample || grid->geometry.rows < 2 || grid->geometry.cols < 2) return;
  grid->geometry = halvedGeometry(grid->geometry);
  if (grid->field) grid->field = &grid->coarse_field.emplace(downsampleField2(*grid->field));
  if (grid->free) grid->free = &grid->coarse_free.emplace(downsampleFreeSpace2(*grid->free));
}

// Objective of one edge, or kInf when it is degenerate, leaves the allowed area or the root cone.
class EdgeCost {
 public:
  EdgeCost(const SearchGrid& grid, const AuthorsRrtParams& params) : grid_(grid), params_(params) {}

  double operator()(const Rc& a, const Rc& b) const {
    const Rc d = b - a;
    const double len = d.norm();
    if (!(len > 0.0)) return kInf;
    const Eigen::Vector2d u = core::GridGeometry::fromCellDirection(d / len);
    double sum = 0.0;
    auto visit = [&](core::CellIndex c) {
      const bool inside = grid_.geometry.contains(c);
      if (grid_.free && (!inside || grid_.free->at(c) == 0)) {
        sum = kInf;  // leaves the drivable area
        return false;
      }
      if (params_.objective == AuthorsRrtParams::Objective::kCellCount || !grid_.field) {
        sum += 1.0;
      } else {
        sum += inside ? std::max(cellEnergy(grid_.field->at(c), u), 1e-6) : 1.0;
      }
      return true;
    };
    if (params_.edge_cells == AuthorsRrtParams::EdgeCells::kBresenham) {
      bresenhamCells(cellOfRc(a), cellOfRc(b), visit);
    } else {
      traverseCellCoords(a, b, visit);
    }
    return sum;
  }

 private:
  const SearchGrid& grid_;
  const AuthorsRrtParams& params_;
};

struct Node {
  Rc p;
  core::CellIndex cell;  // cellOfRc(p)
  int parent = -1;
  double value = 0.0;  // accumulated objective from the root
  std::vector<int> children;
};

class AuthorsTree {
 public:
  AuthorsTree(const Rc& root, const EdgeCost& cost, const AuthorsRrtParams& params,
              const Eigen::Vector2d& heading_rc)
      : cost_(cost),
        params_(params),
        heading_rc_(heading_rc),
        cos_cone_(std::cos(params.root_cone_deg * M_PI / 180.0)) {
    nodes_.push_back({root, cellOfRc(root), -1, 0.0, {}});
  }

  int size() const { return static_cast<int>(nodes_.size()); }
  const Node& node(int i) const { return nodes_[i]; }

  // Nearest node by distance; with the bonus, a node in q's cell beats every other one.
  int nearest(const Rc& q) const {
    const core::CellIndex qc = cellOfRc(q);
    int best = 0;
    double best_d = kInf;
    for (int i = 0; i < size(); ++i) {
      double d = (nodes_[i].p - q).norm();
      if (params_.same_cell_bonus && nodes_[i].cell == qc) d -= 1e9;
      if (d < best_d) best_d = d, best = i;
    }
    return best;
  }

  std::vector<int> near(const Rc& q, double radius) const {
    std::vector<int> out;
    for (int i = 0; i < size(); ++i) {
      if ((nodes_[i].p - q).norm() <= radius) out.push_back(i);
    }
    return out;
  }

  // Edge objective from node `from` to q, kInf where not allowed.
  double edge(int from, const Rc& q) const {
    if (from == 0 && params_.root_cone_deg < 180.0) {
      const Rc d = q - nodes_[0].p;
      const double n = d.norm();
      if (!(n > 0.0) || heading_rc_.dot(d) < cos_cone_ * n) return kInf;
    }
    return cost_(nodes_[from].p, q);
  }

  // Least accumulated parent for q among candidates; -1 when every edge is blocked.
  int chooseParent(const Rc& q, const std::vector<int>& candidates, double* value) const {
    int best = -1;
    *value = kInf;
    for (int c : candidates) {
      if (nodes_[c].value >= *value) continue;  // cannot win: edge values are >= 0
      const double v = nodes_[c].value + edge(c, q);
      if (v < *value) *value = v, best = c;
    }
    return best;
  }

  int add(const Rc& q, int parent, double value) {
    nodes_.push_back({q, cellOfRc(q), parent, value, {}});
    nodes_[parent].children.push_back(size() - 1);
    return size() - 1;
  }

  // Neighbours (not the root) reached more cheaply through `id` are moved under it; an ancestor
  // of `id` never is (that would close a cycle, issue 16 item 1: edge values are >= 1e-6 per
  // cell here, so only a broken objective could get there, but the subtree walk must end).
  void rewire(int id, const std::vector<int>& neighbours) {
    for (int nb : neighbours) {
      if (nb == 0 || nb == id || nb == nodes_[id].parent) continue;
      const double v = nodes_[id].value + cost_(nodes_[id].p, nodes_[nb].p);
      if (v < nodes_[nb].value && !isAncestorOf(nb, id)) reparent(nb, id, v);
    }
  }

 private:
  bool isAncestorOf(int ancestor, int n) const {
    for (int k = n; k >= 0; k = nodes_[k].parent) {
      if (k == ancestor) return true;
    }
    return false;
  }

  void reparent(int id, int parent, double value) {
    auto& siblings = nodes_[nodes_[id].parent].children;
    siblings.erase(std::find(siblings.begin(), siblings.end(), id));
    nodes_[id].parent = parent;
    nodes_[parent].children.push_back(id);
    const double delta = value - nodes_[id].value;
    std::vector<int> stack{id};
    while (!stack.empty()) {
      const int n = stack.back();
      stack.pop_back();
      nodes_[n].value += delta;
      stack.insert(stack.end(), nodes_[n].children.begin(), nodes_[n].children.end());
    }
  }

  const EdgeCost& cost_;
  const AuthorsRrtParams& params_;
  Eigen::Vector2d heading_rc_;
  double cos_cone_;
  std::vector<Node> nodes_;
};

// Draws samples in the disc of `radius` cells around `centre` (cell coordinates).
class DiscSampler {
 public:
  DiscSampler(const AuthorsRrtParams& params, const core::GridGeometry& g, const Rc& centre,
              double radius, std::uint64_t seed)
      : params_(params),
        rows_(g.rows),
        cols_(g.cols),
        centre_(centre),
        radius_(radius),
        glibc_(params.srand_seed),
        rng_(seed) {}

  // nullopt when the rejection loop finds no point (the disc lies outside the grid).
  std::optional<Rc> operator()() {
    if (params_.sampler == AuthorsRrtParams::Sampler::kSeeded) {
      const double r = radius_ * std::sqrt(detail::uniform01(rng_));
      const double phi = 2.0 * M_PI * detail::uniform01(rng_);
      return centre_ + r * Rc(std::cos(phi), std::sin(phi));
    }
    for (int tries = 0; tries < 100000; ++tries) {
      const double u = glibc_.uniform01(), v = glibc_.uniform01();
      const Rc s(u * rows_, v * cols_);
      if ((s - centre_).norm() <= radius_) return s;
    }
    return std::nullopt;
  }

 private:
  const AuthorsRrtParams& params_;
  int rows_, cols_;
  Rc centre_;
  double radius_;
  GlibcRand glibc_;
  std::mt19937_64 rng_;
};

// cv2.circle(thickness 1) around the start cell, in row-major order (np.argwhere's order).
std::vector<core::CellIndex> circleCells(const core::GridGeometry& g, const Rc& start, int radius) {
  cv::Mat1b image = cv::Mat1b::zeros(g.rows, g.cols);
  const core::CellIndex s = cellOfRc(start);
  cv::circle(image, cv::Point(s.col, s.row), radius, cv::Scalar(255), 1, cv::LINE_8);
  std::vector<core::CellIndex> cells;
  for (int r = 0; r < g.rows; ++r) {
    for (int c = 0; c < g.cols; ++c) {
      if (image(r, c) != 0) cells.push_back({r, c});
    }
  }
  return cells;
}

struct Grown {
  int drawn = 0;
  bool cut = false;
};

// Phase 1: samples, steer, choose parent, rewire.
Grown growTree(AuthorsTree& tree, DiscSampler& sample, const AuthorsRrtParams& params, double step,
               double radius, const plugin::PlanRequest& request, const detail::Stopwatch& clock) {
  Grown g;
  for (; g.drawn < params.iterations; ++g.drawn) {
    if (g.drawn % 16 == 0 && clock.ms() > request.time_budget_ms) {
      g.cut = true;
      break;
    }
    const std::optional<Rc> s = sample();
    if (!s) break;
    const int near = tree.nearest(*s);
    const Rc from = tree.node(near).p;
    const double d = (*s - from).norm();
    const Rc q = d <= step ? *s : Rc(from + (*s - from) * (step / d));
    if (tree.edge(near, q) == kInf) continue;
    const std::vector<int> neighbours = tree.near(q, radius);
    double value = kInf;
    const int parent = tree.chooseParent(q, neighbours, &value);
    if (parent < 0) continue;
    tree.rewire(tree.add(q, parent, value), neighbours);
  }
  return g;
}

struct End {
  int parent = -1;  // node the path ends at (or the parent of `target` when it is set)
  std::optional<Rc> target;
  double value = kInf;
};

// Phase 2: every circle cell is connected, as a new node (authors) or only as a candidate end.
End joinTargets(AuthorsTree& tree, const std::vector<core::CellIndex>& ring,
                const AuthorsRrtParams& params, double radius, bool* cut,
                const plugin::PlanRequest& request, const detail::Stopwatch& clock) {
  End best;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    if (i % 16 == 15 && clock.ms() > request.time_budget_ms) {
      *cut = true;
      break;
    }
    const Rc q(ring[i].row, ring[i].col);
    std::vector<int> candidates = tree.near(q, radius);
    if (params.targets_join_tree || candidates.empty()) candidates.push_back(tree.nearest(q));
    double value = kInf;
    const int parent = tree.chooseParent(q, candidates, &value);
    if (parent < 0) continue;
    if (params.targets_join_tree) {
      tree.rewire(tree.add(q, parent, value), candidates);
    } else if (value < best.value) {
      best = {parent, q, value};
    }
  }
  return best;
}

// Output selection among the tree's nodes (authors): least value on the circle or nearest the
// route end.
End selectEnd(const AuthorsTree& tree, const core::GridGeometry& g,
              const std::vector<core::CellIndex>& ring, const AuthorsRrtParams& params,
              const std::optional<Rc>& route_end) {
  End best;
  if (params.goal == AuthorsRrtParams::Goal::kNearestRouteEnd && route_end) {
    double best_d = kInf;
    for (int i = 0; i < tree.size(); ++i) {
      const double d = (tree.node(i).p - *route_end).norm();
      if (d < best_d) best_d = d, best = {i, std::nullopt, tree.node(i).value};
    }
    return best;
  }
  std::vector<std::uint8_t> on_ring(static_cast<std::size_t>(g.rows) * g.cols, 0);
  for (const core::CellIndex& c : ring)
    on_ring[static_cast<std::size_t>(c.row) * g.cols + c.col] = 1;
  for (int i = 1; i < tree.size(); ++i) {
    const core::CellIndex c = tree.node(i).cell;
    if (tree.node(i).value < best.value && g.contains(c) &&
        on_ring[static_cast<std::size_t>(c.row) * g.cols + c.col] != 0) {
      best = {i, std::nullopt, tree.node(i).value};
    }
  }
  return best;
}

std::optional<Rc> routeEndRc(const plugin::PlanRequest& request, const core::GridGeometry& g) {
  if (request.observation == nullptr || request.observation->route_window.empty()) {
    return std::nullopt;
  }
  return g.toCellCoords(request.observation->route_window.points.back());
}

}  // namespace

core::Status AuthorsRrtParams::validate() const {
  if (iterations < 0 || iterations > 1000000) {
    return core::invalidArgument("iterations = " + std::to_string(iterations) +
                                 " must be in [0, 1000000]");
  }
  ORFIELD_RETURN_IF_ERROR(detail::checkRange("radius_m", radius_m, 0.5, 1000.0));
  ORFIELD_RETURN_IF_ERROR(detail::checkRange("step_share", step_share, 1e-4, 1.0));
  ORFIELD_RETURN_IF_ERROR(detail::checkRange("neighbour_share", neighbour_share, 1e-4, 1.0));
  return detail::checkRange("root_cone_deg", root_cone_deg, 1.0, 180.0);
}

core::Expected<AuthorsRrtParams::Sampler> parseAuthorsSampler(std::string_view name) {
  if (name == "glibc_srand0") return AuthorsRrtParams::Sampler::kGlibcSrand0;
  if (name == "seeded") return AuthorsRrtParams::Sampler::kSeeded;
  return core::invalidArgument("sampler '" + std::string(name) +
                               "' is unknown (glibc_srand0, seeded)");
}

core::Expected<AuthorsRrtParams::EdgeCells> parseAuthorsEdgeCells(std::string_view name) {
  if (name == "bresenham") return AuthorsRrtParams::EdgeCells::kBresenham;
  if (name == "exact") return AuthorsRrtParams::EdgeCells::kExact;
  return core::invalidArgument("edge_cells '" + std::string(name) +
                               "' is unknown (bresenham, exact)");
}

AuthorsRrtParams authorsModularParams() {
  AuthorsRrtParams p;
  p.objective = AuthorsRrtParams::Objective::kCellCount;
  p.area = AuthorsRrtParams::Area::kFreeSpace;
  p.goal = AuthorsRrtParams::Goal::kNearestRouteEnd;
  return p;
}

core::Status planAuthorsRrt(const plugin::PlanRequest& given, const AuthorsRrtParams& params,
                            plugin::PlanResult* result) {
  const detail::Stopwatch clock;
  const bool needs_field = params.objective == AuthorsRrtParams::Objective::kFieldEnergy;
  ORFIELD_RETURN_IF_ERROR(detail::checkRequest(given, result, needs_field));
  ORFIELD_RETURN_IF_ERROR(params.validate());
  plugin::PlanDebug& debug = result->debug;
  // A planner that does not need the field plans without a broken one (the Modular baseline).
  plugin::PlanRequest request = given;
  if (!needs_field && request.field && !validatePlanningField(request.field).isOk()) {
    request.field = nullptr;
  }
  if (request.field == nullptr && request.observation == nullptr) {
    debug.status = plugin::PlanStatus::kInvalidInput;
    return core::invalidArgument("authors' RRT* needs a field or an observation (got neither)");
  }
  if (params.goal == AuthorsRrtParams::Goal::kNearestRouteEnd &&
      (request.observation == nullptr || request.observation->route_window.empty())) {
    debug.status = plugin::PlanStatus::kInvalidInput;
    return core::invalidArgument("goal nearest_route_end needs the observation's route window");
  }
  SearchGrid grid;
  prepareGrid(request, params, &grid);
  if (const core::Status st = grid.geometry.validate(); !st.isOk() || grid.geometry.rows < 1) {
    debug.status = plugin::PlanStatus::kInvalidInput;
    return core::invalidArgument("authors' RRT* has no grid to search: " +
                                 (st.isOk() ? std::string("0 cells") : st.message()));
  }
  debug.note = grid.note;
  const core::GridGeometry& g = grid.geometry;
  const int key = static_cast<int>(std::floor(params.radius_m / g.resolution_m + 1e-9));
  const double step = params.step_share * 2.0 * key, radius = params.neighbour_share * 2.0 * key;
  const Rc start = g.toCellCoords(request.start.translation());
  const EdgeCost cost(grid, params);
  AuthorsTree tree(start, cost, params,
                   core::GridGeometry::toCellDirection(request.start.heading()));
  DiscSampler sampler(params, g, start, key, request.seed);

  Grown grown = growTree(tree, sampler, params, step, radius, request, clock);
  const std::vector<core::CellIndex> ring = circleCells(g, start, key);
  End end = joinTargets(tree, ring, params, radius, &grown.cut, request, clock);
  if (params.targets_join_tree || params.goal == AuthorsRrtParams::Goal::kNearestRouteEnd) {
    end = selectEnd(tree, g, ring, params, routeEndRc(request, g));
  }

  if (params.record_tree) {
    for (int i = 1; i < tree.size(); ++i) {
      debug.tree.push_back(core::Path{
          {g.fromCellCoords(tree.node(tree.node(i).parent).p), g.fromCellCoords(tree.node(i).p)}});
    }
  }
  debug.iterations = grown.drawn;
  if (end.parent < 0) {
    // Best effort (anytime): the straight line along the start heading to the circle when the
    // objective allows it (inside the area), else the start alone.
    const Rc ahead = start + key * core::GridGeometry::toCellDirection(request.start.heading());
    result->path.points = {request.start.translation()};
    if (cost(start, ahead) < kInf) result->path.points.push_back(g.fromCellCoords(ahead));
    if (request.field) debug.energy = FieldEnergy(*request.field).path(result->path);
    debug.status = plugin::PlanStatus::kTimeout;
    debug.time_ms = clock.ms();
    debug.note += "no end node could be reached; best effort: straight ahead";
    return core::Status::ok();
  }
  std::vector<Eigen::Vector2d> reversed;
  if (end.target) reversed.push_back(g.fromCellCoords(*end.target));
  for (int n = end.parent; n >= 0; n = tree.node(n).parent) {
    reversed.push_back(g.fromCellCoords(tree.node(n).p));
  }
  result->path.points.assign(reversed.rbegin(), reversed.rend());
  if (request.field) debug.energy = FieldEnergy(*request.field).path(result->path);
  debug.status =
      grown.cut ? plugin::PlanStatus::kApproximateSolution : plugin::PlanStatus::kExactSolution;
  debug.note += std::to_string(tree.size() - 1) + " nodes, " + std::to_string(ring.size()) +
                " circle cells, end value " + std::to_string(end.value) +
                (grown.cut ? ", time budget ran out" : "");
  debug.time_ms = clock.ms();
  return core::Status::ok();
}

}  // namespace orfield::plan
