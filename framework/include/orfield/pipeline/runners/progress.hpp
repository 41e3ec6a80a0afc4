// Progress: a one-line progress report for long runs (count, rate, ETA) on stderr. On a terminal
// it redraws one line; otherwise it prints a line every `log_every_s` seconds.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

#include "orfield/export.hpp"

namespace orfield::pipeline {

class ORFIELD_API Progress {
 public:
  // total < 0: unknown (no ETA). `enabled = false` prints nothing.
  Progress(std::string label, std::int64_t total, bool enabled = true, double log_every_s = 10.0);
  // `done` items so far (including `skipped` ones that cost nothing, e.g. resumed frames).
  void update(std::int64_t done, std::int64_t skipped = 0);
  void finish();
  // "[#####.....] 120/400 frames 35.2/s ETA 0:08" (public for tests).
  static std::string format(const std::string& label, std::int64_t done, std::int64_t total,
                            double rate_per_s, int width = 24);

 private:
  std::string label_;
  std::int64_t total_;
  bool enabled_, tty_;
  double log_every_s_;
  std::chrono::steady_clock::time_point start_, last_print_;
  std::int64_t done_ = 0, skipped_ = 0;
};

}  // namespace orfield::pipeline
