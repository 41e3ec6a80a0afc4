// Field-RRT* on an own compact tree: nodes in flat arrays, children as intrusive sibling lists
// (rewiring moves whole subtrees) and a bucket grid of neighbour_radius_m cells as the
// neighbour index (the reference scans all nodes linearly, method-reference §8.14).
#include "orfield/plan/field_rrt_star.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "orfield/plan/field_filters.hpp"
#include "orfield/plan/planning_circle.hpp"
#include "plan_common.hpp"

namespace orfield::plan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Node {
  Eigen::Vector2d p;
  int parent = -1;
  int first_child = -1;
  int next_sibling = -1;
  double cost = 0.0;  // accumulated field energy from the root
};

class Tree {
 public:
  Tree(const Eigen::Vector2d& root, double extent_m, double bucket_m)
      : origin_(root - Eigen::Vector2d(extent_m, extent_m)), bucket_m_(bucket_m) {
    side_ = static_cast<int>(std::ceil(2.0 * extent_m / bucket_m)) + 1;
    buckets_.resize(static_cast<std::size_t>(side_) * side_);
    add(root, -1, 0.0);
  }

  const Node& node(int i) const { return nodes_[i]; }
  int size() const { return static_cast<int>(nodes_.size()); }

  int add(const Eigen::Vector2d& p, int parent, double cost) {
    const int id = size();
    nodes_.push_back({p, parent, -1, -1, cost});
    if (parent >= 0) link(id, parent);
    buckets_[bucketOf(p)].push_back(id);
    return id;
  }

  // Moves `id` under `parent` with new cost; its subtree's costs shift by the same amount.
  void reparent(int id, int parent, double cost) {
    unlink(id);
    nodes_[id].parent = parent;
    link(id, parent);
    const double delta = cost - nodes_[id].cost;
    stack_.assign(1, id);
    while (!stack_.empty()) {
      const int n = stack_.back();
      stack_.pop_back();
      nodes_[n].cost += delta;
      for (int c = nodes_[n].first_child; c >= 0; c = nodes_[c].next_sibling) stack_.push_back(c);
    }
  }

  int nearest(const Eigen::Vector2d& q) const {
    const int bx = cellX(q), by = cellY(q);
    int best = 0;
    double best_d2 = (nodes_[0].p - q).squaredNorm();
    for (int ring = 0; ring < side_; ++ring) {
      for (int x = bx - ring; x <= bx + ring; ++x) {
        for (int y = by - ring; y <= by + ring; ++y) {
          if (std::max(std::abs(x - bx), std::abs(y - by)) != ring) continue;
          if (x < 0 || y < 0 || x >= side_ || y >= side_) continue;
          for (int id : buckets_[static_cast<std::size_t>(x) * side_ + y]) {
            const double d2 = (nodes_[id].p - q).squaredNorm();
            if (d2 < best_d2) best_d2 = d2, best = id;
          }
        }
      }
      // Every node beyond this ring is at least ring * bucket_m_ away.
      const double reach = ring * bucket_m_;
      if (best_d2 <= reach * reach) break;
    }
    return best;
  }

  // Nodes within `radius` (<= bucket size) of q, appended to out.
  void near(const Eigen::Vector2d& q, double radius, std::vector<int>* out) const {
    out->clear();
    const int bx = cellX(q), by = cellY(q);
    const double r2 = radius * radius;
    for (int x = std::max(bx - 1, 0); x <= std::min(bx + 1, side_ - 1); ++x) {
      for (int y = std::max(by - 1, 0); y <= std::min(by + 1, side_ - 1); ++y) {
        for (int id : buckets_[static_cast<std::size_t>(x) * side_ + y]) {
          if ((nodes_[id].p - q).squaredNorm() <= r2) out->push_back(id);
        }
      }
    }
  }

 private:
  int cellX(const Eigen::Vector2d& p) const {
    return std::clamp(static_cast<int>((p.x() - origin_.x()) / bucket_m_), 0, side_ - 1);
  }
  int cellY(const Eigen::Vector2d& p) const {
    return std::clamp(static_cast<int>((p.y() - origin_.y()) / bucket_m_), 0, side_ - 1);
  }
  std::size_t bucketOf(const Eigen::Vector2d& p) const {
    return static_cast<std::size_t>(cellX(p)) * side_ + cellY(p);
  }
  void link(int id, int parent) {
    nodes_[id].next_sibling = nodes_[parent].first_child;
    nodes_[parent].first_child = id;
  }
  void unlink(int id) {
    const int parent = nodes_[id].parent;
    int* slot = &nodes_[parent].first_child;
    while (*slot != id) slot = &nodes_[*slot].next_sibling;
    *slot = nodes_[id].next_sibling;
    nodes_[id].next_sibling = -1;
  }

  Eigen::Vector2d origin_;
  double bucket_m_;
  int side_ = 1;
  std::vector<Node> nodes_;
  std::vector<std::vector<int>> buckets_;
  std::vector<int> stack_;
};

struct Search {
  const FieldEnergy& energy;
  Tree& tree;
  Eigen::Vector2d heading;
  double cos_cone;
  std::vector<int> neighbours;

  bool edgeAllowed(int from, const Eigen::Vector2d& to) const {
    if (from != 0) return true;
    const Eigen::Vector2d d = to - tree.node(0).p;
    const double n = d.norm();
    return n > 0.0 && heading.dot(d) >= cos_cone * n;
  }

  // Least-energy parent among `neighbours` (and `fallback`) for a node at q; -1 when none.
  int chooseParent(const Eigen::Vector2d& q, int fallback, double* cost) {
    int best = -1;
    double best_cost = kInf;
    auto consider = [&](int c) {
      const double base = tree.node(c).cost;
      if (base >= best_cost || !edgeAllowed(c, q)) return;
      const double e = energy.segment(tree.node(c).p, q, best_cost - base);
      if (base + e < best_cost) best_cost = base + e, best = c;
    };
    if (fallback >= 0) consider(fallback);
    for (int c : neighbours) consider(c);
    *cost = best_cost;
    return best;
  }

  void rewire(int id) {
    const Node& n = tree.node(id);
    for (int nb : neighbours) {
      if (nb == 0 || nb == n.parent || nb == id) continue;
      const double limit = tree.node(nb).cost - n.cost;
      if (limit <= 0.0) continue;
      const double e = energy.segment(n.p, tree.node(nb).p, limit);
      if (e < limit) tree.reparent(nb, id, n.cost + e);
    }
  }
};

}  // namespace

core::Status FieldRrtStarParams::validate() const {
  if (iterations < 0 || iterations > 1000000) {
    return core::invalidArgument("iterations = " + std::to_string(iterations) +
                                 " must be in [0, 1000000]");
  }
  ORFIELD_RETURN_IF_ERROR(detail::checkRange("radius_m", radius_m, 0.1, 1000.0));
  ORFIELD_RETURN_IF_ERROR(detail::checkRange("step_m", step_m, 0.01, 100.0));
  ORFIELD_RETURN_IF_ERROR(
      detail::checkRange("neighbour_radius_m", neighbour_radius_m, 0.01, 100.0));
  ORFIELD_RETURN_IF_ERROR(detail::checkRange("root_cone_deg", root_cone_deg, 1.0, 180.0));
  ORFIELD_RETURN_IF_ERROR(detail::checkRange("target_phase_share", target_phase_share, 0.0, 0.9));
  return EnergyOptions{obstacle_weight, nullptr}.validate();
}

core::Expected<FieldRrtStarParams> fieldRrtStarProfile(std::string_view name) {
  FieldRrtStarParams p;
  if (name == "paper_kitti") {
    p.step_m = 1.0;
    p.neighbour_radius_m = 2.0;
  } else if (name == "paper_campus") {
    p.step_m = 0.75;
    p.neighbour_radius_m = 1.5;
  } else if (name == "authors_code") {
    // 0.05 and 0.1 of 2 x 62 cells of 0.32 m (method-reference §5.2).
    p.step_m = 0.05 * 2 * 62 * 0.32;
    p.neighbour_radius_m = 0.1 * 2 * 62 * 0.32;
    p.radius_m = 62 * 0.32;
    p.downsample = true;
  } else {
    return core::invalidArgument("field_rrt_star profile '" + std::string(name) +
                                 "' is unknown (paper_kitti, paper_campus, authors_code)");
  }
  return p;
}

core::Status planFieldRrtStar(const plugin::PlanRequest& request, const FieldRrtStarParams& params,
                              plugin::PlanResult* result) {
  const detail::Stopwatch clock;
  ORFIELD_RETURN_IF_ERROR(detail::checkRequest(request, result, /*needs_field=*/true));
  ORFIELD_RETURN_IF_ERROR(params.validate());
  plugin::PlanDebug& debug = result->debug;
  const core::OrField& full = *request.field;
  const core::Grid<std::uint8_t>* free = detail::matchingFreeSpace(request);
  if (params.obstacle_weight > 0.0 && free == nullptr) {
    debug.note = "obstacle_weight set but no matching free space: field energy only; ";
  }
  const bool coarse = params.downsample && full.geometry().rows >= 2 && full.geometry().cols >= 2;
  core::OrField coarse_field;
  core::Grid<std::uint8_t> coarse_free;
  if (coarse) {
    coarse_field = downsampleField2(full);
    if (free != nullptr) coarse_free = downsampleFreeSpace2(*free);
  }
  const core::OrField& field = coarse ? coarse_field : full;
  const core::Grid<std::uint8_t>* search_free = coarse && free ? &coarse_free : free;
  const FieldEnergy energy(field, {params.obstacle_weight, search_free});

  const Eigen::Vector2d root = request.start.translation();
  const double bucket = std::max(params.neighbour_radius_m, 0.05 * params.radius_m);
  Tree tree(root, params.radius_m + params.step_m, bucket);
  Search search{
      energy, tree, request.start.heading(), std::cos(params.root_cone_deg * M_PI / 180.0), {}};
  std::mt19937_64 rng(request.seed);

  // Phase 1: grow the tree until the iterations or the phase's share of the budget are spent.
  const double grow_budget = request.time_budget_ms * (1.0 - params.target_phase_share);
  int drawn = 0;
  bool cut = false;
  for (; drawn < params.iterations; ++drawn) {
    if (drawn % 16 == 0 && clock.ms() > grow_budget) {
      cut = true;
      break;
    }
    const double rr = params.radius_m * std::sqrt(detail::uniform01(rng));
    const double phi = 2.0 * M_PI * detail::uniform01(rng);
    const Eigen::Vector2d sample = root + rr * Eigen::Vector2d(std::cos(phi), std::sin(phi));
    const int near = tree.nearest(sample);
    const Eigen::Vector2d from = tree.node(near).p;
    const double d = (sample - from).norm();
    if (!(d > 1e-9)) continue;
    const Eigen::Vector2d q =
        d <= params.step_m ? sample : from + (sample - from) * (params.step_m / d);
    tree.near(q, params.neighbour_radius_m, &search.neighbours);
    double cost = kInf;
    const int parent = search.chooseParent(q, near, &cost);
    if (parent < 0) continue;
    const int id = tree.add(q, parent, cost);
    search.rewire(id);
  }

  // Phase 2: pseudo targets, every cell of the planning circle connected by choose-parent.
  const std::vector<core::CellIndex> ring =
      planningCircleCells(field.geometry(), root, params.radius_m);
  double best_cost = kInf;
  int best_parent = -1;
  Eigen::Vector2d best_target = root;
  std::size_t tried = 0;
  for (const core::CellIndex& cell : ring) {
    if (tried > 0 && tried % 16 == 0 && clock.ms() > request.time_budget_ms) {
      cut = true;
      break;
    }
    ++tried;
    const Eigen::Vector2d t = field.geometry().centreOf(cell);
    tree.near(t, params.neighbour_radius_m, &search.neighbours);
    double cost = kInf;
    const int parent =
        search.chooseParent(t, search.neighbours.empty() ? tree.nearest(t) : -1, &cost);
    if (parent >= 0 && cost < best_cost) best_cost = cost, best_parent = parent, best_target = t;
  }

  if (params.record_tree) {
    debug.tree.reserve(tree.size());
    for (int i = 1; i < tree.size(); ++i) {
      debug.tree.push_back(core::Path{{tree.node(tree.node(i).parent).p, tree.node(i).p}});
    }
  }
  debug.iterations = drawn;
  if (best_parent < 0) {
    debug.status = plugin::PlanStatus::kTimeout;
    debug.time_ms = clock.ms();
    debug.note += "no pseudo target could be connected";
    return core::Status::ok();
  }
  std::vector<Eigen::Vector2d> reversed{best_target};
  for (int n = best_parent; n >= 0; n = tree.node(n).parent) reversed.push_back(tree.node(n).p);
  result->path.points.assign(reversed.rbegin(), reversed.rend());
  debug.energy =
      coarse ? FieldEnergy(full, {params.obstacle_weight, free}).path(result->path) : best_cost;
  debug.status =
      cut ? plugin::PlanStatus::kApproximateSolution : plugin::PlanStatus::kExactSolution;
  debug.note +=
      std::to_string(tree.size() - 1) + " nodes, " + std::to_string(tried) + " of " +
      std::to_string(ring.size()) + " pseudo targets" + (cut ? ", time budget ran out" : "") +
      (coarse ? ", searched on 2x2 block means (search energy " + std::to_string(best_cost) + ")"
              : "");
  debug.time_ms = clock.ms();
  return core::Status::ok();
}

}  // namespace orfield::plan
