// Memory-bounded DTW (observe/dtw.hpp): the same path and result as the quadratic form for every
// budget, and a 1 M-point route within an address-space limit that the quadratic form exceeds.
#include "orfield/observe/dtw.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <fstream>
#include <limits>
#include <random>

#include "orfield/core/sanitizer.hpp"
#include "orfield/observe/route_window.hpp"
#include "reference_dtw.hpp"

namespace {

using orfield::core::Path;
using orfield::observe::dtwAlign;
using orfield::observe::dtwAlignWithin;

Path randomWalk(std::mt19937& rng, int points, bool ties) {
  std::normal_distribution<double> step(0.0, 1.0);
  std::uniform_int_distribution<int> grid(0, 3);  // integer coordinates: many exact ties
  Path p;
  Eigen::Vector2d q(0, 0);
  for (int k = 0; k < points; ++k) {
    q += ties ? Eigen::Vector2d(grid(rng), grid(rng) - 1.5) : Eigen::Vector2d(step(rng), step(rng));
    p.points.push_back(q);
  }
  return p;
}

TEST(Dtw, EveryBudgetGivesTheQuadraticFormsResultOnRandomInput) {
  std::mt19937 rng(1616);
  std::uniform_int_distribution<int> size(1, 80);
  // 1 byte: every block is one row (the deepest split); 64 bytes and 1 kB: splits of a few
  // levels; the default: no split at these sizes.
  const std::size_t budgets[] = {1, 64, 1024, orfield::observe::kDtwStepBudgetBytes};
  for (int trial = 0; trial < 300; ++trial) {
    const bool ties = trial % 2 == 1;
    const Path traj = randomWalk(rng, size(rng), ties), route = randomWalk(rng, size(rng), ties);
    const auto expected = orfield::test::quadraticDtw(traj, route);
    for (const std::size_t budget : budgets) {
      ASSERT_EQ(dtwAlignWithin(traj, route, budget), expected)
          << "trial " << trial << ": " << traj.size() << " x " << route.size() << ", budget "
          << budget << " bytes";
    }
  }
}

TEST(Dtw, EmptyInputGivesAnEmptyAlignment) {
  Path one;
  one.points.push_back({0, 0});
  EXPECT_TRUE(dtwAlignWithin(Path{}, one, 1).empty());
  EXPECT_TRUE(dtwAlignWithin(one, Path{}, 1).empty());
}

// The process's address space now [bytes] (first field of /proc/self/statm, in pages).
std::size_t addressSpaceBytes() {
  std::ifstream statm("/proc/self/statm");
  std::size_t pages = 0;
  statm >> pages;
  return pages * static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
}

// Issue 16: a 1 M-point route took 3.9 GB. 2000 poses against 1 M route points under an
// address-space limit 256 MB above what the process holds: the quadratic form's step bits alone
// (2 bits a cell: 500 MB) would not fit, the bounded form (64 MB of steps and a few 8 MB cost
// rows) does, and aligns every pose with the route point beside it.
TEST(Dtw, AMillionPointRouteAlignsWithinABoundedAddressSpace) {
#ifdef ORFIELD_ADDRESS_SANITIZER
  GTEST_SKIP() << "address-space limits cannot be set under ASan (its shadow memory is "
                  "terabytes of address space); the release build runs this check";
#else
  constexpr std::size_t kPoses = 2000, kRoutePoints = 1000000;
  constexpr std::size_t kHeadroom = std::size_t{256} << 20;
  static_assert(kPoses * kRoutePoints / 4 > kHeadroom, "the quadratic form must not fit");
  Path traj, route;
  for (std::size_t k = 0; k < kPoses; ++k) traj.points.push_back({double(k), 0.5});
  const double spacing = double(kPoses) / kRoutePoints;  // 2 mm
  for (std::size_t k = 0; k < kRoutePoints; ++k) route.points.push_back({k * spacing, 0.0});

  rlimit old{};
  ASSERT_EQ(getrlimit(RLIMIT_AS, &old), 0);
  rlimit limited = old;
  limited.rlim_cur = addressSpaceBytes() + kHeadroom;
  ASSERT_EQ(setrlimit(RLIMIT_AS, &limited), 0);
  std::vector<std::size_t> matched;
  bool out_of_memory = false;
  try {
    matched = dtwAlign(traj, route);
  } catch (const std::bad_alloc&) {
    out_of_memory = true;
  }
  ASSERT_EQ(setrlimit(RLIMIT_AS, &old), 0);
  ASSERT_FALSE(out_of_memory) << "dtwAlign ran out of a 256 MB address-space headroom";
  ASSERT_EQ(matched.size(), kPoses);
  for (std::size_t k = 0; k < kPoses; ++k)
    ASSERT_NEAR(route.points[matched[k]].x(), traj.points[k].x(), 1e-9) << "pose " << k;
#endif
}

}  // namespace
