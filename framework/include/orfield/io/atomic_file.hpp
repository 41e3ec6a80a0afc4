// Atomic file writes: content goes to a temporary file beside the target, which is then renamed
// over it, so a killed process never leaves a half-written result file.
#pragma once

#include <filesystem>
#include <string_view>

#include "orfield/core/status.hpp"
#include "orfield/export.hpp"

namespace orfield::io {

ORFIELD_API core::Status writeFileAtomic(const std::filesystem::path& file,
                                         std::string_view content);

}  // namespace orfield::io
