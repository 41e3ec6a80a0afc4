#include "orfield/pipeline/reports/method_style.hpp"

#include <cctype>

#include "orfield/observe/picture_palette.hpp"

namespace orfield::pipeline {

observe::Rgb methodColour(std::size_t index) { return observe::paletteColour(index); }

std::string fileSafe(const std::string& name) {
  std::string out;
  for (char c : name) {
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '.' || c == '_') {
      out += c;
    } else if (c == '\'') {
      out += "_prime";
    } else {
      out += '_';
    }
  }
  return out;
}

}  // namespace orfield::pipeline
