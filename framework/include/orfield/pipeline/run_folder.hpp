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

}  // namespace orfield::pipeline
