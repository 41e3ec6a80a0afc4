// The own Field-RRT*'s compact tree (private to framework/src/plan, tested in
// tests/unit/plan/rrt_tree_test.cpp): nodes in flat arrays, children as intrusive sibling lists
// (rewiring moves whole subtrees) and a bucket grid of neighbour_radius_m cells as the
// neighbour index (the reference scans all nodes linearly, method-reference §8.14).
//
// The tree stays a tree: reparent() refuses to move a node under its own descendant. Costs are
// shifted per subtree (not recomputed), so a node can sit a rounding step below its parent on a
// zero-energy edge (one inside a single cell); without the check rewiring such a node's
// ancestor under it closes a cycle, and the subtree walk then never ends (issue 16 item 1).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "orfield/plan/field_energy.hpp"

namespace orfield::plan::detail {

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

  // True when `ancestor` is `n` or lies on the path from `n` to the root.
  bool isAncestorOf(int ancestor, int n) const {
    for (int k = n; k >= 0; k = nodes_[k].parent) {
      if (k == ancestor) return true;
    }
    return false;
  }

  // Moves `id` under `parent` with new cost; its subtree's costs shift by the same amount.
  // Refuses (false, nothing changed) when `parent` is `id` or one of its descendants.
  bool reparent(int id, int parent, double cost) {
    if (isAncestorOf(id, parent)) return false;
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
    return true;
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

// Choose-parent and rewire on `tree` by accumulated field energy; `neighbours` holds the
// candidates of the current query (Tree::near()).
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
    constexpr double kInf = std::numeric_limits<double>::infinity();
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

  // Moves each neighbour reached more cheaply through `id` under it; returns how many moved.
  // An ancestor of `id` is never moved (Tree::reparent refuses it), however small the gain.
  int rewire(int id) {
    int moved = 0;
    const Node& n = tree.node(id);
    for (int nb : neighbours) {
      if (nb == 0 || nb == n.parent || nb == id) continue;
      const double limit = tree.node(nb).cost - n.cost;
      if (limit <= 0.0) continue;
      const double e = energy.segment(n.p, tree.node(nb).p, limit);
      if (e < limit && tree.reparent(nb, id, n.cost + e)) ++moved;
    }
    return moved;
  }
};

}  // namespace orfield::plan::detail
