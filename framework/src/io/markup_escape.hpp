// Private helper: text escaped for XML and HTML (attributes in double quotes included): & < > "
// become entities, everything else is kept byte for byte.
#pragma once

#include <string>
#include <string_view>

namespace orfield::io {

inline std::string escapeMarkup(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace orfield::io
