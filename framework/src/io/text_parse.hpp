// Private helpers for the text readers: whole-file reads and locale-free number parsing that
// name the file and line of a bad value.
#pragma once

#include <charconv>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "orfield/core/expected.hpp"

namespace orfield::io::detail {

core::Expected<std::string> readWholeFile(const std::filesystem::path& file);

// Splits on spaces, tabs and `separator` (besides whitespace); empty fields are skipped.
std::vector<std::string_view> splitFields(std::string_view line, char separator = ' ');

// Parses a double; on failure returns false.
inline bool parseDouble(std::string_view text, double* out) {
  const char* end = text.data() + text.size();
  auto result = std::from_chars(text.data(), end, *out);
  return result.ec == std::errc() && result.ptr == end;
}

// Calls fn(line_number (1-based), line) for every non-blank line; stops at the first error.
template <class Fn>
core::Status forEachLine(const std::string& text, Fn&& fn) {
  std::size_t start = 0;
  std::size_t number = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    ++number;
    std::string_view line(text.data() + start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.find_first_not_of(" \t") != std::string_view::npos) {
      ORFIELD_RETURN_IF_ERROR(fn(number, line));
    }
    if (end == text.size()) break;
    start = end + 1;
  }
  return core::Status::ok();
}

}  // namespace orfield::io::detail
