// budgetMs: the time a planner call took, as its time-budget tests judge it: the smaller of the
// wall time and the process CPU time of the call [ms]. A loaded machine that preempts the call
// inflates only the wall time, so the tests do not depend on an idle machine; a planner that works
// on in worker threads past its budget has CPU >= wall and is held to the wall clock.
#pragma once

#include <algorithm>
#include <chrono>
#include <ctime>

namespace orfield::test {

template <class Call>
double budgetMs(Call&& call) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t cpu0 = std::clock();
  call();
  const double cpu_ms = 1000.0 * static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  const double wall_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return std::min(cpu_ms, wall_ms);
}

}  // namespace orfield::test
