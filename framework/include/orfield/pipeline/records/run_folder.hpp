// Run folders: every run writes runs/<YYYYmmdd-HHMMSS>_<name>/ and re-points runs/latest at it.
#pragma once

#include <filesystem>
#include <string>

#include "orfield/core/expected.hpp"
#include "orfield/export.hpp"

namespace orfield::pipeline {

// Creates <base>/<timestamp>_<name>/ (with a numeric suffix if it exists) and the `latest` link.
ORFIELD_API core::Expected<std::filesystem::path> createRunFolder(const std::filesystem::path& base,
                                                                  const std::string& name);

// Where <base>/latest points now (empty when there is no such link).
ORFIELD_API std::filesystem::path latestRunTarget(const std::filesystem::path& base);

// Undoes createRunFolder after a run that produced nothing: removes `dir` and points <base>/latest
// back at `previous_latest` (or removes the link when it is empty).
ORFIELD_API core::Status discardRunFolder(const std::filesystem::path& base,
                                          const std::filesystem::path& dir,
                                          const std::filesystem::path& previous_latest);

}  // namespace orfield::pipeline
