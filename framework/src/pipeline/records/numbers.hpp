// Private to framework/src/pipeline: the numbers of the run folders' files, written once. A number
// with fixed digits (printf's "%.*f"; fixedOrDash writes "-" for a value that is not finite, as the
// markdown tables do), and the median of a sample (the mean of the two middle values of an even
// count; `empty` when there are none). Used by the records (csv_text.hpp), the reports and the
// runners.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

namespace orfield::pipeline {

inline std::string fixedDigits(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

inline std::string fixedOrDash(double v, int digits) {
  return std::isfinite(v) ? fixedDigits(v, digits) : std::string("-");
}

inline double median(std::vector<double> v,
                     double empty = std::numeric_limits<double>::quiet_NaN()) {
  if (v.empty()) return empty;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace orfield::pipeline
