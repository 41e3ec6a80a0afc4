#include "text_parse.hpp"

#include <cstdio>

namespace orfield::io::detail {

core::Expected<std::string> readWholeFile(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    return core::notFound("file " + file.string() + " does not exist or is not a regular file");
  }
  std::FILE* f = std::fopen(file.c_str(), "rb");
  if (f == nullptr) return core::ioError("cannot open " + file.string() + " for reading");
  std::string text;
  const auto size = std::filesystem::file_size(file, ec);
  text.resize(ec ? 0 : size);
  const std::size_t got = text.empty() ? 0 : std::fread(text.data(), 1, text.size(), f);
  std::fclose(f);
  if (got != text.size()) return core::ioError("short read of " + file.string());
  return text;
}

std::vector<std::string_view> splitFields(std::string_view line, char separator) {
  std::vector<std::string_view> out;
  auto is_space = [](char c) { return c == ' ' || c == '\t'; };
  if (separator == ' ') {
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && is_space(line[i])) ++i;
      std::size_t j = i;
      while (j < line.size() && !is_space(line[j])) ++j;
      if (j > i) out.push_back(line.substr(i, j - i));
      i = j;
    }
    return out;
  }
  std::size_t i = 0;
  while (true) {
    std::size_t j = line.find(separator, i);
    if (j == std::string_view::npos) j = line.size();
    std::string_view field = line.substr(i, j - i);
    while (!field.empty() && is_space(field.front())) field.remove_prefix(1);
    while (!field.empty() && is_space(field.back())) field.remove_suffix(1);
    out.push_back(field);
    if (j == line.size()) break;
    i = j + 1;
  }
  return out;
}

}  // namespace orfield::io::detail
