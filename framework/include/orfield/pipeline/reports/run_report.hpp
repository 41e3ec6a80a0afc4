// report.html: the one page of a run folder a person opens first. It holds the tables of
// summary.md and timing.md (converted to HTML), then every picture of viz/ (the fused
// trajectories first, then the panels grouped by sequence and frame), each linked to its file,
// and it refers only to files inside the folder by relative paths, so it opens from the folder
// with a browser and no server (file://). Written with the summaries
// (pipeline/reports/summary.hpp).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "orfield/core/status.hpp"
#include "orfield/export.hpp"

namespace orfield::pipeline {

// The markdown the summaries write, as HTML: "#"-headings, pipe tables (the row of dashes marks
// the header), paragraphs, **bold** and `code`. Everything else is escaped text.
ORFIELD_API std::string markdownToHtml(std::string_view markdown);

// The pictures of `dir`/viz in the report's order, as paths relative to `dir` ("viz/....png").
ORFIELD_API std::vector<std::string> reportPictures(const std::filesystem::path& dir);

// Writes `dir`/report.html atomically from `dir`/summary.md, `dir`/timing.md (each optional) and
// the pictures. Errors name the file.
ORFIELD_API core::Status writeRunReport(const std::filesystem::path& dir);

}  // namespace orfield::pipeline
