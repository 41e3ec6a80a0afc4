// Reading a run folder's JSON-lines file (metrics.jsonl, drive.jsonl), private to
// framework/src/pipeline: every parsable line becomes a record, an unparsable one (the partial last
// line of a killed run) is counted; a missing file gives no records.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "orfield/core/expected.hpp"

namespace orfield::pipeline {

// `Out` has `records` and `dropped_lines`; `parse(line)` returns Expected<record>.
template <class Out, class Parse>
core::Expected<Out> readJsonLines(const std::filesystem::path& file, Parse parse) {
  Out out;
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) return out;
  std::ifstream in(file);
  if (!in) return core::ioError(file.string() + ": cannot open");
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    auto record = parse(line);
    if (!record) {
      ++out.dropped_lines;
      continue;
    }
    out.records.push_back(std::move(record.value()));
  }
  return out;
}

}  // namespace orfield::pipeline
