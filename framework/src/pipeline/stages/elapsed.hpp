// Wall-clock stage timing shared by the runners (private to framework/src/pipeline).
#pragma once

#include <chrono>

namespace orfield::pipeline {

using Clock = std::chrono::steady_clock;

// Milliseconds since t0.
inline double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

}  // namespace orfield::pipeline
