// The own Field-RRT*'s tree (framework/src/plan/rrt_tree.hpp): rewiring never moves a node under
// its own descendant, even when a rounding-level cost step on a zero-energy edge makes it look
// cheaper (issue 16 item 1: before, that closed a cycle and the subtree walk never ended).
#include "rrt_tree.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>

#include "orfield/core/or_field.hpp"
#include "orfield/core/sanitizer.hpp"
#include "orfield/plan/field_energy.hpp"

namespace {

using orfield::plan::FieldEnergy;
using orfield::plan::detail::Search;
using orfield::plan::detail::Tree;

// Every node reaches the root in fewer steps than there are nodes (no cycle).
bool isATree(const Tree& tree) {
  for (int i = 0; i < tree.size(); ++i) {
    int steps = 0;
    for (int k = i; k != 0; k = tree.node(k).parent) {
      if (k < 0 || ++steps > tree.size()) return false;
    }
  }
  return true;
}

// root -> a -> b -> c, all in one cell of a uniform field (every edge between them has energy
// 0: the cell holding a segment's start is not counted), with c a rounding step cheaper than a:
// the costs a subtree shift in Tree::reparent can leave behind.
struct RoundingLevelChain {
  orfield::core::OrField field{orfield::core::GridGeometry::centred(1.0, 10, 10)};
  FieldEnergy energy{field};
  Tree tree{Eigen::Vector2d::Zero(), 5.0, 2.0};
  int a, b, c;

  RoundingLevelChain() {
    for (auto& v : field.vectors().values()) v = Eigen::Vector2f(1.f, 0.f);
    a = tree.add({2.1, 0.1}, 0, 1.0);
    b = tree.add({2.2, 0.2}, a, 1.0);
    c = tree.add({2.3, 0.3}, b, std::nextafter(1.0, 0.0));
  }
};

// Runs `body` bounded to 5 s and 1 GiB and exits 0 when it returns true. Under ASan only the time
// is bounded (core/sanitizer.hpp); a cycle in the tree still fails the test by its alarm.
template <class Body>
[[noreturn]] void exitWithBounded(Body& body) {
  alarm(5);
  if (!orfield::core::kAddressSanitizer) {
    const rlimit limit{1ul << 30, 1ul << 30};
    setrlimit(RLIMIT_AS, &limit);
  }
  std::_Exit(body() ? 0 : 1);
}

// Runs `body` in a child process: a hang or runaway memory fails the test instead of stalling
// the suite.
template <class Body>
void boundedRun(Body body) {
  EXPECT_EXIT(exitWithBounded(body), ::testing::ExitedWithCode(0), "");
}

TEST(RrtTree, ReparentRefusesToMoveANodeUnderItsOwnDescendant) {
  boundedRun([] {
    RoundingLevelChain s;
    const bool refused = !s.tree.reparent(s.a, s.c, 0.5) && !s.tree.reparent(s.a, s.a, 0.5);
    return refused && s.tree.node(s.a).parent == 0 && s.tree.node(s.a).cost == 1.0 &&
           isATree(s.tree);
  });
  RoundingLevelChain s;
  ASSERT_EQ(s.energy.segment(s.tree.node(s.c).p, s.tree.node(s.a).p), 0.0);
  EXPECT_TRUE(s.tree.reparent(s.c, s.a, 1.0)) << "a sibling move is fine";
  EXPECT_EQ(s.tree.node(s.c).parent, s.a);
  EXPECT_TRUE(isATree(s.tree));
}

TEST(RrtTree, RewireOnARoundingLevelGainNeverClosesACycle) {
  boundedRun([] {
    RoundingLevelChain s;
    Search search{s.energy, s.tree, Eigen::Vector2d(1.0, 0.0), 0.0, {s.a, s.b, s.c}};
    const int moved = search.rewire(s.c);  // a looks 1 ulp cheaper through c: must stay put
    return moved == 0 && s.tree.node(s.a).parent == 0 && isATree(s.tree);
  });
}

TEST(RrtTree, RewireOnAnExactTieMovesNothing) {
  RoundingLevelChain s;
  const int d = s.tree.add({2.4, 0.4}, s.b, s.tree.node(s.b).cost);  // cost 1, like a
  Search search{s.energy, s.tree, Eigen::Vector2d(1.0, 0.0), 0.0, {s.a, s.b, s.c, d}};
  EXPECT_EQ(search.rewire(d), 0);
  EXPECT_EQ(s.tree.node(s.a).parent, 0);
  EXPECT_TRUE(isATree(s.tree));
}

}  // namespace
