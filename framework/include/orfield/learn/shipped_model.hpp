// The shipped DeepOrField model: models/deeporfield.pt (+ .json card) of the source tree, copied
// to <build>/share/orfield/models/ and installed to <prefix>/share/orfield/models/. Found from
// the location of liborfield_learn.so itself, so the build tree and an install both work.
#pragma once

#include <filesystem>

#include "orfield/core/expected.hpp"
#include "orfield/export.hpp"

namespace orfield::learn {

inline constexpr const char* kShippedModelName = "deeporfield.pt";

// <dir of liborfield_learn.so>/../share/orfield/models; not checked for existence.
ORFIELD_API std::filesystem::path shippedModelDir();
// shippedModelDir() / kShippedModelName, or notFound naming where it looked.
ORFIELD_API core::Expected<std::filesystem::path> shippedModelPath();

}  // namespace orfield::learn
