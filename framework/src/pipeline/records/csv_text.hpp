// Private to framework/src/pipeline: the cells of the run folders' CSV files (results.csv,
// drive.csv). A number with fixed digits, empty when not finite; a text cell quoted when it holds a
// comma, a quote or a line break (quotes doubled, line breaks become spaces so that a row is one
// line).
#pragma once

#include <cmath>
#include <string>

#include "numbers.hpp"

namespace orfield::pipeline {

inline std::string csvNumber(double v, int digits) {
  return std::isfinite(v) ? fixedDigits(v, digits) : std::string();
}

inline std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') {
      out += "\"\"";
    } else if (c == '\n' || c == '\r') {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out + "\"";
}

}  // namespace orfield::pipeline
